// make_checkpoint: writes examples/0000046000.sav, a real (small) checkpoint of the push scene's
// pile (examples/push.py: 60-80 m Hertz particles, the manual's material, walls 0-2 with wall 1
// the pushing wall) settled by the engine and saved with captureWorld + writeCheckpoint, so
// `vboxc --check` of syn_erosion.py and syn_sedimentation.py reads a checkpoint our runtime made.
// Usage: make_checkpoint OUT.sav   (exit 0 done, 2 usage, 3 the settling failed, 4 I/O)
#include "io/WorldCheckpoint.h"

#include <cstdio>

using namespace vbox;

int main(int argc, char **argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_checkpoint OUT.sav\n");
    return 2;
  }
  World w;
  ExecutionPlan plan;
  plan.threads = 1;
  w.setPlan(plan);
  Material m;
  m.density = 2500;
  m.shear = 2.9e9;
  m.poiss = 0.2;
  m.damp = 0.4;
  m.model = VBOX_MODEL_HERTZ;
  w.setDefaultMaterial(m);
  const double width = 2000, height = 1000;
  bool ok = w.setBox(0, 0, width + 100, height + 500) == Status::Ok &&
            w.createWall(0, 0, 10, width, 10, 0, 0, 0) == Status::Ok &&
            w.createWall(1, 10, height, 10, 10, 0, 0, 0) == Status::Ok &&
            w.createWall(2, width, 10, width, height, 0, 0, 0) == Status::Ok;
  const std::int32_t group = w.particles().groupIndex("ball_rand");
  // A loose square lattice of alternating 60 and 80 m radii that settles under gravity.
  for (int row = 0; ok && row < 5; ++row)
    for (int col = 0; ok && col < 11; ++col) {
      std::uint64_t id = 0;
      ok = w.addParticle(100 + 170 * col, 100 + 170 * row, (row + col) % 2 ? 80.0 : 60.0, group, &id) == Status::Ok;
    }
  ok = ok && w.setTimeStep(1e-2) == Status::Ok && w.setGravity(0, -9.8) == Status::Ok &&
       w.cycle(3000) == Status::Ok;
  if (!ok) {
    std::fprintf(stderr, "make_checkpoint: error: %s\n", w.lastError().c_str());
    return 3;
  }
  io::IoStatus s = io::writeCheckpoint(io::captureWorld(w, {1, 2, 3, 4}), argv[1]);
  if (!s.ok()) {
    std::fprintf(stderr, "make_checkpoint: error: %s\n", s.message().c_str());
    return io::kExitIoError;
  }
  return 0;
}
