// glibc's malloc parameters for the engine's reallocated arrays (MemoryPolicy.h).
#include "engine/MemoryPolicy.h"

#include <climits>
#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace vbox {

void keepFreedMemoryMapped() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    // 32 MiB is the largest mmap threshold glibc accepts on 64-bit (HEAP_MAX_SIZE / 2); a
    // fixed threshold also stops glibc from moving it with each freed block. The process is
    // a simulation whose peak is its working set, so the heap's top is never trimmed.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, INT_MAX);
  });
#endif
}

} // namespace vbox
