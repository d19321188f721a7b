// Handing freed heap back to the system. glibc keeps freed blocks for reuse, and the stages allocate differently:
// the background field's hundreds of MB of small blocks, once freed, would stay in the process under the
// recombination's own. Given back, the peak is the larger stage's instead of their sum (docs/benchmarks.md).
#pragma once
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace hexdom {

inline void give_back_freed_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

// Buffers of a megabyte or more (candidate lists, face lists, result arrays) mapped on their own, so that freeing one
// gives it back at once; glibc's default threshold climbs with every such free and then serves them from the heap,
// whose freed pages stay. For the program's main(): it sets a process-wide malloc parameter.
inline void map_large_buffers_separately() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

}  // namespace hexdom
