#pragma once
// The process's allocation policy for frame processing.
namespace homesight {

// Freed memory stays with the process. Stages free and allocate buffers of megabytes every frame
// (clouds, normals, point lists); glibc returns blocks above its mmap threshold to the kernel on
// free and maps fresh pages on the next malloc, and its threshold adapts to the sizes freed so
// far, so whether a stage paid for fresh pages depended on what other stages had freed:
// segmentation.geometric measured 15.8 or 6.3 ms per frame in the same pipeline (BENCHMARKS.md,
// "End-to-end pipeline"). Blocks up to 32 MiB then come from the heap, which keeps up to 1 GiB of
// freed memory mapped. `homesight` calls it first thing; a program embedding the SDK may too.
// HOMESIGHT_MALLOC=default in the environment keeps the C library's policy. Returns whether the
// policy was changed (false also where the C library is not glibc).
bool keep_freed_memory();

}  // namespace homesight
