// The C ABI (vboxrt.h): world life cycle, error codes and messages, selections, queries.
#include "vboxrt.h"

#include <gtest/gtest.h>

#include <string>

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
  vbox_world *w = vbox_create();
  vbox_material m = disk2500();
  ASSERT_EQ(vbox_set_default_material(w, &m), VBOX_OK);
  ASSERT_EQ(vbox_set_param(w, VBOX_PARAM_DT, 1e-4), VBOX_OK);
  ASSERT_EQ(vbox_set_param(w, VBOX_PARAM_GRAVITY_Y, -9.8), VBOX_OK);
  ASSERT_EQ(vbox_wall_create(w, 0, 0.0, 0.0, 10.0, 0.0, 1e7, 1e7, 0.3), VBOX_OK);
  int32_t g = vbox_group_index(w, "sand");
  for (int k = 0; k < 10; ++k)
    ASSERT_EQ(vbox_add_particle(w, 0.5 + k * 1.0, 0.5, 0.5, g, nullptr), VBOX_OK);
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

} // namespace
