// The C ABI (vboxrt.h): world life cycle, error codes and messages, selections, queries.
#include "vboxrt.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

vbox_material disk2500() {
  vbox_material m{};
  m.density = 2500.0;
  m.kn = 1e7;
  m.ks = 1e7;
  m.fric = 0.3;
  m.damp = 0.7;
  m.model = VBOX_MODEL_LINEAR;
  return m;
}

int rightHalf(void *, double x, double, int32_t) { return x > 5.0; }

// Ten balls of radius 0.5 m of group "sand" in a row just on a floor wall, under gravity, DT
// 1e-4 s; null if a call of the set-up failed.
vbox_world *tenBallsOnAFloor(int32_t *group) {
  vbox_world *w = vbox_create();
  vbox_material m = disk2500();
  bool ok = vbox_set_default_material(w, &m) == VBOX_OK &&
            vbox_set_param(w, VBOX_PARAM_DT, 1e-4) == VBOX_OK &&
            vbox_set_param(w, VBOX_PARAM_GRAVITY_Y, -9.8) == VBOX_OK &&
            vbox_wall_create(w, 0, 0.0, 0.0, 10.0, 0.0, 1e7, 1e7, 0.3) == VBOX_OK;
  *group = vbox_group_index(w, "sand");
  for (int k = 0; k < 10 && ok; ++k)
    ok = vbox_add_particle(w, 0.5 + k * 1.0, 0.5, 0.5, *group, nullptr) == VBOX_OK;
  if (ok)
    return w;
  vbox_destroy(w);
  return nullptr;
}

TEST(CApi, BadInputIsAnErrorWithMessage) {
  vbox_world *w = vbox_create();
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(vbox_add_particle(w, 0.0, 0.0, -1.0, -1, nullptr), VBOX_ERR_INPUT);
  EXPECT_NE(std::string(vbox_last_error(w)).find("radius"), std::string::npos);
  EXPECT_EQ(vbox_set_box(w, 0, 0, 10, 10), VBOX_OK);
  EXPECT_EQ(vbox_add_particle(w, 20.0, 5.0, 1.0, -1, nullptr), VBOX_ERR_INPUT);
  EXPECT_NE(std::string(vbox_last_error(w)).find("outside BOX"), std::string::npos);
  EXPECT_EQ(vbox_add_particle(w, 1.0, 5.0, 0.5, -1, nullptr), VBOX_OK);
  EXPECT_EQ(vbox_cycle(w, 1), VBOX_ERR_INPUT); // no DT, no density
  EXPECT_NE(std::string(vbox_last_error(w)).find("DT"), std::string::npos);
  EXPECT_EQ(vbox_set_param(w, VBOX_PARAM_DT, 1e-4), VBOX_OK);
  EXPECT_EQ(vbox_cycle(w, 1), VBOX_ERR_INPUT);
  EXPECT_NE(std::string(vbox_last_error(w)).find("density"), std::string::npos);
  EXPECT_EQ(vbox_set_param(w, 999, 1.0), VBOX_ERR_INPUT);
  EXPECT_EQ(vbox_wall_set_velocity(w, 42, 1.0, 0.0), VBOX_ERR_INPUT);
  vbox_destroy(w);
}

TEST(CApi, SettleOnFloorThroughTheAbi) {
  int32_t g = -1;
  vbox_world *w = tenBallsOnAFloor(&g);
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(vbox_particle_count(w), 10u);
  vbox_selection right{nullptr, 0, rightHalf, nullptr};
  ASSERT_EQ(vbox_set_colour(w, &right, 3), VBOX_OK);
  ASSERT_EQ(vbox_cycle(w, 6000), VBOX_OK) << vbox_last_error(w);
  vbox_particle_view v;
  vbox_particles_view(w, &v);
  int coloured = 0;
  for (uint64_t i = 0; i < v.n; ++i) {
    coloured += v.colour[i] == 3;
    EXPECT_NEAR(v.y[i], 0.5 - 3.848451e-3, 2e-5); // static overlap mg/K, PHYSICS V2
    EXPECT_EQ(v.group[i], g);
  }
  EXPECT_EQ(coloured, 5);
  EXPECT_NEAR(vbox_top(w, nullptr), 1.0 - 3.848451e-3, 2e-5);
  EXPECT_EQ(vbox_step(w), 6000u);
  uint64_t ids[2] = {0, 9};
  vbox_selection two{ids, 2, nullptr, nullptr};
  ASSERT_EQ(vbox_delete(w, &two), VBOX_OK);
  EXPECT_EQ(vbox_particle_count(w), 8u);
  vbox_destroy(w);
}

// The per-chunk arrays follow the chunks (World::placeChunks): a world whose particles were all
// deleted after a run still cycles, with no chunk left.
TEST(CApi, AWorldEmptiedAfterARunStillCycles) {
  int32_t g = -1;
  vbox_world *w = tenBallsOnAFloor(&g);
  ASSERT_NE(w, nullptr);
  ASSERT_EQ(vbox_cycle(w, 100), VBOX_OK) << vbox_last_error(w);
  vbox_selection all{nullptr, 0, nullptr, nullptr};
  ASSERT_EQ(vbox_delete(w, &all), VBOX_OK);
  EXPECT_EQ(vbox_particle_count(w), 0u);
  ASSERT_EQ(vbox_cycle(w, 10), VBOX_OK) << vbox_last_error(w);
  EXPECT_EQ(vbox_step(w), 110u);
  vbox_destroy(w);
}

TEST(CApi, RunUntilWallMoved) {
  vbox_world *w = vbox_create();
  vbox_material m = disk2500();
  vbox_set_default_material(w, &m);
  vbox_set_param(w, VBOX_PARAM_DT, 1e-3);
  ASSERT_EQ(vbox_wall_create(w, 7, 0.0, 10.0, 0.0, 0.0, 1e7, 1e7, 0.0), VBOX_OK);
  ASSERT_EQ(vbox_add_particle(w, 5.0, 5.0, 0.5, -1, nullptr), VBOX_OK);
  EXPECT_EQ(vbox_run_wall_distance(w, 7, 1.0, 0), VBOX_ERR_INPUT); // wall at rest
  ASSERT_EQ(vbox_wall_set_velocity(w, 7, 2.0, 0.0), VBOX_OK);
  ASSERT_EQ(vbox_run_wall_distance(w, 7, 1.0, 0), VBOX_OK) << vbox_last_error(w);
  EXPECT_EQ(vbox_step(w), 500u);
  EXPECT_NEAR(vbox_wall_travelled(w, 7), 1.0, 1e-12);
  vbox_destroy(w);
}

// PHYSICS.md §5: a Hertz ball touching a linear one has no contact law (PFC 4.0 forbids
// mixing). CYC returns the input error with a message, runs no step, and runs once the
// models agree.
TEST(CApi, MixedHertzAndLinearModelsAreAnError) {
  vbox_world *w = vbox_create();
  vbox_material m = disk2500();
  ASSERT_EQ(vbox_set_default_material(w, &m), VBOX_OK);
  ASSERT_EQ(vbox_set_param(w, VBOX_PARAM_DT, 1e-4), VBOX_OK);
  ASSERT_EQ(vbox_add_particle(w, 4.6, 5.0, 0.5, -1, nullptr), VBOX_OK);
  ASSERT_EQ(vbox_add_particle(w, 5.4, 5.0, 0.5, -1, nullptr), VBOX_OK); // overlapping 0.2
  vbox_material hertz = m;
  hertz.shear = 2.9e9;
  hertz.poiss = 0.2;
  hertz.model = VBOX_MODEL_HERTZ;
  vbox_selection right{nullptr, 0, rightHalf, nullptr};
  const uint32_t hertzFields = VBOX_MAT_SHEAR | VBOX_MAT_POISS | VBOX_MAT_MODEL;
  ASSERT_EQ(vbox_set_material(w, &right, hertzFields, &hertz), VBOX_OK);
  EXPECT_EQ(vbox_cycle(w, 10), VBOX_ERR_INPUT);
  EXPECT_NE(std::string(vbox_last_error(w)).find("Hertz and linear particles are mixed"),
            std::string::npos)
      << vbox_last_error(w);
  EXPECT_EQ(vbox_step(w), 0u);
  vbox_selection everyone{nullptr, 0, [](void *, double, double, int32_t) { return 1; }, nullptr};
  ASSERT_EQ(vbox_set_material(w, &everyone, hertzFields, &hertz), VBOX_OK);
  EXPECT_EQ(vbox_cycle(w, 10), VBOX_OK) << vbox_last_error(w);
  EXPECT_EQ(vbox_step(w), 10u);
  vbox_destroy(w);
}

} // namespace

namespace {

int calls = 0;
void countingForces(const vbox_kernel_config *c, vbox_kernel_view *v, uint64_t b, uint64_t e) {
  ++calls;
  vbox_kernel_contact_forces(c, v, b, e);
}

TEST(CApi, SpecialisedKernelsOnlyWhenTheyCoverTheFeatures) {
  vbox_world *w = vbox_create();
  vbox_material m = disk2500();
  vbox_set_default_material(w, &m);
  vbox_set_param(w, VBOX_PARAM_DT, 1e-4);
  vbox_set_param(w, VBOX_PARAM_GRAVITY_Y, -9.8);
  ASSERT_EQ(vbox_add_particle(w, 0.0, 5.0, 0.5, -1, nullptr), VBOX_OK);
  vbox_kernel_config cfg;
  vbox_kernel_config_get(w, &cfg);
  EXPECT_TRUE(cfg.features & VBOX_FEAT_GRAVITY);
  EXPECT_TRUE(cfg.features & VBOX_FEAT_UNIFORM_MATERIAL);
  EXPECT_EQ(cfg.damp, 0.7);
  // Kernels compiled without gravity must not run this scene.
  vbox_set_step_kernels(w, cfg.features & ~VBOX_FEAT_GRAVITY, countingForces, vbox_kernel_integrate);
  ASSERT_EQ(vbox_cycle(w, 10), VBOX_OK);
  EXPECT_EQ(calls, 0);
  vbox_set_step_kernels(w, cfg.features, countingForces, vbox_kernel_integrate);
  ASSERT_EQ(vbox_cycle(w, 10), VBOX_OK);
  EXPECT_EQ(calls, 10);
  vbox_destroy(w);
}

// Issue 6: a wall fast enough to drive a particle's centre past its line in one step loses
// the particle silently (the one-sided wall does not push from behind). The push of
// tests/stability/fast_wall*.py on a smaller pile: 4 hexagonal rows of 15 of the manual's 60 m
// Hertz spheres (DAMP 0.4, no friction) on a floor between walls 1 (x = 10) and 2 (x = 2000),
// settled 500 steps at DT 0.05, then wall 1 pushed 500 m at `speed` with DT 1e-3, on
// `threads` threads.
struct FastWallPush {
  uint64_t crossings = 0, behindWall = 0;
  std::vector<std::string> warnings;
  std::vector<double> x, y;
};

FastWallPush fastWallPush(double speed, int threads) {
  vbox_world *w = vbox_create();
  const vbox_material m{2500.0, 0.0, 0.4, 0.0, 0.0, 2.9e9, 0.2, VBOX_MODEL_HERTZ}; // DAMP 0.4, no friction
  EXPECT_EQ(vbox_set_default_material(w, &m), VBOX_OK);
  EXPECT_EQ(vbox_set_box(w, 0.0, 0.0, 2100.0, 1500.0), VBOX_OK);
  EXPECT_EQ(vbox_set_param(w, VBOX_PARAM_DISK, 0.0), VBOX_OK);
  EXPECT_EQ(vbox_set_param(w, VBOX_PARAM_THREADS, threads), VBOX_OK);
  EXPECT_EQ(vbox_set_param(w, VBOX_PARAM_GRAVITY_Y, -9.8), VBOX_OK);
  EXPECT_EQ(vbox_wall_create(w, 0, 0.0, 10.0, 2000.0, 10.0, 0.0, 0.0, 0.0), VBOX_OK);
  EXPECT_EQ(vbox_wall_create(w, 1, 10.0, 1000.0, 10.0, 10.0, 0.0, 0.0, 0.0), VBOX_OK);
  EXPECT_EQ(vbox_wall_create(w, 2, 2000.0, 10.0, 2000.0, 1000.0, 0.0, 0.0, 0.0), VBOX_OK);
  for (int row = 0; row < 4; ++row)
    for (int k = 0; k < 15; ++k)
      EXPECT_EQ(vbox_add_particle(w, 71.0 + 121.0 * k + 60.5 * (row % 2), 71.0 + 105.0 * row, 60.0, -1,
                                  nullptr),
                VBOX_OK);
  FastWallPush r;
  vbox_set_warning_hook(
      w, [](void *user, const char *msg) { static_cast<FastWallPush *>(user)->warnings.push_back(msg); }, &r);
  EXPECT_EQ(vbox_set_param(w, VBOX_PARAM_DT, 0.05), VBOX_OK);
  EXPECT_EQ(vbox_cycle(w, 500), VBOX_OK) << vbox_last_error(w);
  EXPECT_EQ(vbox_wall_crossings_get(w), 0u);
  EXPECT_EQ(vbox_set_param(w, VBOX_PARAM_DT, 1e-3), VBOX_OK);
  EXPECT_EQ(vbox_wall_set_velocity(w, 1, speed, 0.0), VBOX_OK);
  EXPECT_EQ(vbox_run_wall_distance(w, 1, 500.0, 0), VBOX_OK) << vbox_last_error(w);
  r.crossings = vbox_wall_crossings_get(w);
  vbox_particle_view v;
  vbox_particles_view(w, &v);
  r.x.assign(v.x, v.x + v.n);
  r.y.assign(v.y, v.y + v.n);
  for (double x : r.x)
    r.behindWall += x <= 510.0 ? 1 : 0; // wall 1 now at x = 510
  vbox_destroy(w);
  return r;
}

std::size_t crossingWarnings(const FastWallPush &r) {
  std::size_t n = 0;
  for (const std::string &m : r.warnings)
    if (m.find("passed through wall") != std::string::npos) {
      ++n;
      EXPECT_NE(m.find("lower DT or slow the wall"), std::string::npos) << m;
    }
  return n;
}

TEST(CApi, FastWallCrossingsAreCountedAndWarnedOnce) {
  // 2000 m/s: 2 m per step, the wall outruns the spheres' contact response.
  FastWallPush fast = fastWallPush(2000.0, 1);
  EXPECT_EQ(fast.crossings, 16u);
  EXPECT_EQ(fast.behindWall, fast.crossings); // every particle behind went through the wall
  EXPECT_EQ(crossingWarnings(fast), 1u);
  EXPECT_NE(fast.warnings.back().find("passed through wall 1"), std::string::npos);
  // The check only observes: 2 threads, same crossings and the same bits.
  FastWallPush two = fastWallPush(2000.0, 2);
  EXPECT_EQ(two.crossings, fast.crossings);
  EXPECT_EQ(two.x, fast.x);
  EXPECT_EQ(two.y, fast.y);
  // fast_wall_250.py's speed: a few still go through.
  FastWallPush medium = fastWallPush(250.0, 1);
  EXPECT_EQ(medium.crossings, 3u);
  EXPECT_EQ(medium.behindWall, medium.crossings);
  // fast_wall_warned.py's 200 m/s: pushed, none through, no crossing warning.
  FastWallPush slow = fastWallPush(200.0, 1);
  EXPECT_EQ(slow.crossings, 0u);
  EXPECT_EQ(slow.behindWall, 0u);
  EXPECT_EQ(crossingWarnings(slow), 0u);
}

} // namespace
