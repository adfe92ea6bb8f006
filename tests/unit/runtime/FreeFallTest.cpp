// V1 free fall (PHYSICS.md §12): discrete leapfrog law and local damping's first step.
#include "TestScenes.h"

namespace vbox::test {
namespace {

TEST(FreeFall, LeapfrogAfter100Steps) {
  World w;
  uint64_t id = addBall(w, 0.0, 100.0, 0.5, linear(2500.0, 1e4, 1e4));
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  ASSERT_EQ(w.setTimeStep(0.01), Status::Ok);
  ASSERT_EQ(w.cycle(100), Status::Ok) << w.lastError();
  const ParticleStore &p = w.particles();
  EXPECT_NEAR(p.y[at(w, id)], 95.051000, 1e-9);
  EXPECT_NEAR(p.vy[at(w, id)], -9.8, 1e-9);
  EXPECT_EQ(p.x[at(w, id)], 0.0);
}

TEST(FreeFall, LocalDampingFirstStepUndamped) {
  World w;
  uint64_t id = addBall(w, 0.0, 100.0, 0.5, linear(2500.0, 1e4, 1e4, 0.0, 0.4));
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
  ASSERT_EQ(w.setTimeStep(0.01), Status::Ok);
  ASSERT_EQ(w.cycle(100), Status::Ok) << w.lastError();
  EXPECT_NEAR(w.particles().vy[at(w, id)], -5.919200, 1e-9);
  EXPECT_NEAR(w.particles().y[at(w, id)], 96.991400, 1e-9);
}

TEST(FreeFall, SphereMassFromDiskOff) {
  World w;
  ASSERT_EQ(w.setDisk(false), Status::Ok);
  uint64_t id = addBall(w, 0.0, 0.0, 70.0, hertz(2500.0, 2.9e9, 0.2));
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(w.particles().mass[at(w, id)], 2500.0 * 4.0 / 3.0 * pi * 70 * 70 * 70, 1e-3);
  EXPECT_NEAR(w.particles().mass[at(w, id)], 3.591888e9, 1e3);
  ASSERT_EQ(w.setDisk(true), Status::Ok);
  EXPECT_NEAR(w.particles().mass[at(w, id)], 2500.0 * pi * 70 * 70, 1e-6);
  EXPECT_NEAR(w.particles().inertia[at(w, id)], 0.5 * w.particles().mass[at(w, id)] * 4900.0, 1e-3);
}

} // namespace
} // namespace vbox::test
