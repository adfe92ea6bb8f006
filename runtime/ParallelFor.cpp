// parallelFor over chunks: the only OpenMP in the project (TEAM.md, TOOLCHAIN.md).
#include "engine/ParallelFor.h"

#include <omp.h>

namespace vbox {

void parallelForChunks(uint64_t nChunks, int threads, void (*task)(void *, uint64_t),
                       void *closure) {
  int64_t n = static_cast<int64_t>(nChunks);
  if (threads == 1 || n <= 1) {
    for (int64_t c = 0; c < n; ++c)
      task(closure, static_cast<uint64_t>(c));
    return;
  }
  int t = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(t)
  for (int64_t c = 0; c < n; ++c)
    task(closure, static_cast<uint64_t>(c));
}

int defaultThreadCount() { return omp_get_max_threads(); }

} // namespace vbox
