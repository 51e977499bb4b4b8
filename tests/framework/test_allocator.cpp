// keep_freed_memory: after it, a freed block of megabytes stays with the process (the next one
// of that size reuses its pages); HOMESIGHT_MALLOC=default leaves the C library's policy alone.
#include <cstdlib>
#include <cstring>

#include "homesight/runtime/allocator.h"
#include "test_support.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// Under a sanitizer malloc is the sanitizer's own (no glibc heap, a quarantine for freed blocks).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define HOMESIGHT_GLIBC_HEAP 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define HOMESIGHT_GLIBC_HEAP 0
#endif
#endif
#if !defined(HOMESIGHT_GLIBC_HEAP) && defined(__GLIBC__)
#define HOMESIGHT_GLIBC_HEAP 1
#endif
#if !defined(HOMESIGHT_GLIBC_HEAP)
#define HOMESIGHT_GLIBC_HEAP 0
#endif

TEST_CASE("HOMESIGHT_MALLOC=default keeps the C library's policy") {
  setenv("HOMESIGHT_MALLOC", "default", 1);
  CHECK_FALSE(homesight::keep_freed_memory());
  unsetenv("HOMESIGHT_MALLOC");
}

#if HOMESIGHT_GLIBC_HEAP
TEST_CASE("a freed 8 MB block stays mapped, and the next one reuses it") {
  REQUIRE(homesight::keep_freed_memory());
  constexpr std::size_t kSize = 8u << 20;
  const std::size_t mapped_before = mallinfo2().hblkhd;  // bytes in blocks mmapped on their own
  char* a = static_cast<char*>(std::malloc(kSize));
  REQUIRE(a != nullptr);
  std::memset(a, 1, kSize);
  CHECK(mallinfo2().hblkhd == mapped_before);  // from the heap, not a mapping of its own
  std::free(a);
  CHECK(mallinfo2().fordblks >= kSize);  // kept by the process, free for the next malloc
  char* b = static_cast<char*>(std::malloc(kSize));
  CHECK(b == a);
  std::free(b);
}
#endif
