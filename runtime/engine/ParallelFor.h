// parallelFor over chunks, and parallel sessions that keep one thread team for many loops: the
// runtime's only parallel loops (implemented in ParallelFor.cpp).
#ifndef VBOX_ENGINE_PARALLELFOR_H
#define VBOX_ENGINE_PARALLELFOR_H

#include <cstdint>
#include <type_traits>

namespace vbox {

/// Run task(closure, c) for every chunk c in [0, nChunks) on `threads` threads (0: the
/// OpenMP default). Chunks must write disjoint outputs; then results do not depend on the
/// thread count. An exception a task throws, on any thread, is rethrown here: on several
/// threads once every chunk has run (the first one, if several chunks throw), on one thread
/// at once.
void parallelForChunks(uint64_t nChunks, int threads, void (*task)(void *, uint64_t),
                       void *closure);

/// Convenience over a callable `f(uint64_t chunk)`.
template <typename F> void parallelFor(uint64_t nChunks, int threads, F &&f) {
  using Fn = std::remove_reference_t<F>;
  parallelForChunks(nChunks, threads,
                    [](void *c, uint64_t chunk) { (*static_cast<Fn *>(c))(chunk); },
                    const_cast<void *>(static_cast<const void *>(&f)));
}

/// Run first(closure, c) and then(closure, c) for every chunk c in [0, nChunks), where then(c)
/// may start once first(d) has finished for every d from firstNeeded[c] (<= c; null: 0) to c
/// (then(c) reads what they wrote, and no other first(c') reads what then(c) writes or writes
/// what it reads). On one thread it runs first(0), then(0), first(1), then(1), ... (chunk c's
/// data still in cache). In a parallel session it is one loop of the team: each thread runs
/// the firsts of its static share of the chunks in order, each followed by its then where the
/// firsts that needs are done, and then the share's other thens, waiting for the firsts they
/// need, so a chunk keeps its thread for both (see ParallelFor.cpp); on several threads
/// outside a session, two parallelFor loops. Results do not depend on the thread count where
/// each task writes disjoint outputs. An exception a task throws is rethrown here: in a
/// session once every task has run, on one thread at once, as two loops after the loop it
/// was thrown in.
void parallelForChainedChunks(uint64_t nChunks, int threads, void (*first)(void *, uint64_t),
                              void (*then)(void *, uint64_t), void *closure,
                              const uint64_t *firstNeeded = nullptr);

/// Convenience over two callables `first(uint64_t chunk)` and `then(uint64_t chunk)`.
template <typename F, typename G>
void parallelForChained(uint64_t nChunks, int threads, F &&first, G &&then,
                        const uint64_t *firstNeeded = nullptr) {
  using Fn = std::remove_reference_t<F>;
  using Gn = std::remove_reference_t<G>;
  struct Pair {
    Fn *first;
    Gn *then;
  } pair{&first, &then};
  parallelForChainedChunks(
      nChunks, threads, [](void *c, uint64_t chunk) { (*static_cast<Pair *>(c)->first)(chunk); },
      [](void *c, uint64_t chunk) { (*static_cast<Pair *>(c)->then)(chunk); }, &pair,
      firstNeeded);
}

/// Run body(closure) on the calling thread with `threads` threads (0: the OpenMP default)
/// standing by: every parallelFor it issues runs on that team, whose threads wait for the next
/// loop by polling briefly before they sleep, instead of a new OpenMP region per loop (whose
/// threads sleep between loops: a wake-up per loop). The threads claim a loop's chunks (their
/// own static share first), so one that comes late leaves its chunks to the others. Results
/// are those of parallelFor.
/// Exceptions thrown by the body propagate after the team has stopped.
void parallelSessionRun(int threads, void (*body)(void *), void *closure);

/// Convenience over a callable `f()`.
template <typename F> void parallelSession(int threads, F &&f) {
  using Fn = std::remove_reference_t<F>;
  parallelSessionRun(threads, [](void *c) { (*static_cast<Fn *>(c))(); },
                     const_cast<void *>(static_cast<const void *>(&f)));
}

/// Number of threads the OpenMP runtime would use by default.
int defaultThreadCount();

} // namespace vbox

#endif
