// parallelFor over chunks: the runtime's only parallel loop (implemented in ParallelFor.cpp).
#ifndef VBOX_ENGINE_PARALLELFOR_H
#define VBOX_ENGINE_PARALLELFOR_H

#include <cstdint>
#include <type_traits>

namespace vbox {

/// Run task(closure, c) for every chunk c in [0, nChunks) on `threads` threads (0: the
/// OpenMP default). Chunks must write disjoint outputs; then results do not depend on the
/// thread count.
void parallelForChunks(uint64_t nChunks, int threads, void (*task)(void *, uint64_t),
                       void *closure);

/// Convenience over a callable `f(uint64_t chunk)`.
template <typename F> void parallelFor(uint64_t nChunks, int threads, F &&f) {
  using Fn = std::remove_reference_t<F>;
  parallelForChunks(nChunks, threads,
                    [](void *c, uint64_t chunk) { (*static_cast<Fn *>(c))(chunk); },
                    const_cast<void *>(static_cast<const void *>(&f)));
}

/// Number of threads the OpenMP runtime would use by default.
int defaultThreadCount();

} // namespace vbox

#endif
