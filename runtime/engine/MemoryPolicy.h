// How the process's allocator treats the engine's large arrays (docs/performance.md "Freed
// memory kept mapped").
#pragma once

namespace vbox {

/// Makes glibc's malloc serve blocks of up to 32 MiB from its heap and keep the heap's freed
/// top instead of returning it to the kernel, once per process (later calls do nothing). The
/// engine frees and reallocates its list, slice and good-state arrays as their sizes change;
/// by default glibc maps each large block afresh and unmaps it when freed, so every
/// reallocation touches new pages, one page fault per 4 KiB (14 us each on a paravirtualised
/// VM). The cost: the resident size stays at the run's peak, its temporaries included. Elsewhere
/// than glibc it does nothing.
void keepFreedMemoryMapped();

} // namespace vbox
