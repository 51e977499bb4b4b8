#include "homesight/runtime/allocator.h"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace homesight {

bool keep_freed_memory() {
  const char* policy = std::getenv("HOMESIGHT_MALLOC");
  if (policy && std::strcmp(policy, "default") == 0) return false;
#if defined(__GLIBC__)
  // 32 MiB is the largest mmap threshold glibc accepts on 64-bit systems (a VGA cloud is 9.8 MB).
  const bool threshold = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim = mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024) == 1;
  return threshold && trim;
#else
  return false;
#endif
}

}  // namespace homesight
