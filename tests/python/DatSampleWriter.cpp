// Writes a small layered run pushed by a wall (three all_*.dat frames) for test_vboxplot.py.
#include "io/AtomicFile.h"
#include "io/DatFile.h"

#include <cmath>
#include <cstdio>

using namespace vbox::io;

int main(int argc, char **argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  std::string dir = argv[1];
  if (IoStatus s = makeDirectories(dir); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 4;
  }
  for (int k = 0; k < 3; ++k) {
    FrameData f;
    f.step = 2000u * static_cast<unsigned>(k);
    f.time = 100.0 * k;
    const double wallX = 10 + 200.0 * f.time;
    std::uint64_t id = 0;
    for (int row = 0; row < 20; ++row)
      for (int col = 0; col < 100; ++col) {
        double x = 50 + 100.0 * col + (row % 2) * 50.0, y = 50 + 100.0 * row;
        if (x < wallX + 50)
          continue;
        // Layers thicken towards the wall as it pushes (a wedge).
        double uplift = 1.0 + 0.3 * k * std::exp(-(x - wallX) / 2000.0);
        f.addParticle(id++, x, y * uplift, 48, static_cast<std::uint8_t>(row / 5));
      }
    f.walls.push_back(WallSegment{0, 0, 10, 10000, 10, 0, 0, 5});
    f.walls.push_back(WallSegment{1, wallX, 3000, wallX, 10, 2, 0, 7});
    if (IoStatus s = writeDat(f.view(), datFileName(dir, f.step)); !s.ok()) {
      std::fprintf(stderr, "%s\n", s.message().c_str());
      return 4;
    }
  }
  return 0;
}
