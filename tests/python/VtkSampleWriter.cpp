// Writes a known run of three frames as VTK (raw and zlib) for test_vtk_reader.py to read with VTK itself.
#include "io/VtkWriter.h"

#include "io/AtomicFile.h"

#include <cstdio>
#include <string>

using namespace vbox::io;

namespace {

/// Frame k of the sample: 5 particles in a row, values that encode (frame, particle).
FrameData sampleFrame(int k) {
  FrameData f;
  f.step = 1000u * static_cast<unsigned>(k);
  f.time = 0.05 * 1000 * k;
  f.groupNames = {"ball_rand", "top"};
  for (int i = 0; i < 5; ++i) {
    f.addParticle(100 + i, 120.0 * i + k, 60.0 + 0.5 * k, 60.0 + i, static_cast<std::uint8_t>(i % 10),
                  static_cast<std::int32_t>(i % 2));
    f.vx.back() = 0.1 * i;
    f.vy.back() = -0.2 * k;
    f.spin.back() = 0.01 * i * k;
    f.fx.back() = 1e6 * i;
    f.fy.back() = -9.8 * (i + 1);
  }
  f.fixFlags[0] = kFixX | kFixY | kFixSpin;
  f.bonds.push_back(BondLink{0, 1, true, 2.5e5});
  f.bonds.push_back(BondLink{1, 2, true, -1.5e5});
  f.bonds.push_back(BondLink{3, 4, false, 0.0});
  f.walls.push_back(WallSegment{0, 0.0, 10.0, 40000.0, 10.0, 0.0, 0.0, 5});
  f.walls.push_back(WallSegment{1, 10.0 + 2.0 * f.time, 10000.0, 10.0 + 2.0 * f.time, 10.0, 2.0, 0.0, 7});
  return f;
}

} // namespace

int main(int argc, char **argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  std::string dir = argv[1];
  for (auto [sub, encoding] : {std::pair{"raw", VtkEncoding::Raw}, std::pair{"zlib", VtkEncoding::Zlib}}) {
    std::string out = dir + "/" + sub;
    if (IoStatus s = makeDirectories(out); !s.ok()) {
      std::fprintf(stderr, "%s\n", s.message().c_str());
      return 4;
    }
    PvdCollection pvd(out, "vbox", encoding);
    for (int k = 0; k < 3; ++k) {
      FrameData f = sampleFrame(k);
      if (IoStatus s = pvd.addFrame(f.view()); !s.ok()) {
        std::fprintf(stderr, "%s\n", s.message().c_str());
        return 4;
      }
    }
  }
  return 0;
}
