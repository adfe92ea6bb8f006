// gen_placement_bench: GEN time and packing fraction for the push scene scaled from 1.4·10^4 to
// 1.4·10^6 particles (not a test: numbers for docs/generation.md). Usage: gen_placement_bench
#include "generate/GenPlacement.h"

#include <ctime>
#include <cmath>
#include <cstdio>

using namespace vbox;

static void run(const char* name, GenRequest req) {
  Random random;
  // CPU time of this process: the machine is shared, wall time is noisy.
  const std::clock_t t0 = std::clock();
  const GenResult g = placeParticles(req, {}, random);
  const double s = double(std::clock() - t0) / CLOCKS_PER_SEC;
  // Covered fraction of the whole rectangle, and of an interior window 10 largest radii from
  // the walls (the walls order the first layers).
  const double margin = 10.0 * req.radii.back();
  double area = 0, inner = 0;
  std::size_t small = 0;
  for (std::size_t i = 0; i < g.r.size(); ++i) {
    const double a = M_PI * g.r[i] * g.r[i];
    area += a;
    if (g.x[i] >= req.xMin + margin && g.x[i] < req.xMax - margin && g.y[i] >= req.yMin + margin &&
        g.y[i] < req.yMax - margin)
      inner += a;
    small += g.r[i] == req.radii.front();
  }
  const double fraction = area / ((req.xMax - req.xMin) * (req.yMax - req.yMin));
  const double innerFraction =
      inner / ((req.xMax - req.xMin - 2 * margin) * (req.yMax - req.yMin - 2 * margin));
  std::printf("%-34s placed %8zu (%5.1f%% r=%g) full %d  fraction %.4f (interior %.4f)  "
              "darts/placed %.2f  %.3f s CPU  %.2f M/s\n",
              name, g.x.size(), 100.0 * small / g.x.size(), req.radii.front(), g.full, fraction,
              innerFraction, double(g.darts) / g.x.size(), s, g.x.size() / s / 1e6);
}

int main() {
  for (double scale : {1.0, 0.316227766, 0.1}) {
    GenRequest req;
    req.num = 100000000;
    req.radii = {60.0 * scale, 80.0 * scale};
    req.xMin = 10.0;
    req.xMax = 40000.0;
    req.yMin = 10.0;
    req.yMax = 10000.0;
    char name[64];
    std::snprintf(name, sizeof name, "push 40x10 km, r %g/%g m", req.radii[0], req.radii[1]);
    run(name, req);
  }
  GenRequest mono;
  mono.num = 100000000;
  mono.radii = {1.0};
  mono.xMin = 0.0;
  mono.xMax = 1000.0;
  mono.yMin = 0.0;
  mono.yMax = 1000.0;
  run("mono 1000x1000, r 1", mono);
  GenRequest partial = mono;
  partial.num = 100000;
  run("mono NUM 100000 (below full)", partial);
  return 0;
}
