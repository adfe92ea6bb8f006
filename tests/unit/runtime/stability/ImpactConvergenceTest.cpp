// Convergence of our engine on the two-particle Hertz impact (PHYSICS.md §12 V3; issue 6):
// the error of the contact time against DT must fall with an observed order between 1.7
// and 2.3, since the leapfrog cycle is second order. docs/accuracy.md has the table.
#include "vboxrt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

constexpr double kR = 70.0, kG = 2.9e9, kNu = 0.2, kRho = 2500.0, kV = 1.0; // ±1 m/s

/// Johnson's exact contact time 2·I·δ_max/v_rel with I = ∫₀¹ dx/√(1−x^{5/2}) =
/// (2/5)·B(2/5, 1/2), δ_max = (5 m* v_rel²/(4 h_n))^{2/5} (V3: 0.925963 s).
double exactContactTime() {
  double m = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
  double hn = 2.0 * kG * std::sqrt(2.0 * kR) / (3.0 * (1.0 - kNu));
  double vRel = 2.0 * kV;
  double delta = std::pow(5.0 * (m / 2.0) * vRel * vRel / (4.0 * hn), 0.4);
  double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * integral * delta / vRel;
}

/// Contact time in the engine: from the first step with overlap to the last, with the
/// crossings of zero overlap interpolated linearly between steps.
double engineContactTime(double dt) {
  vbox_world* w = vbox_create();
  vbox_set_box(w, -1e4, -1e4, 1e4, 1e4);
  vbox_set_param(w, VBOX_PARAM_DISK, 0.0);
  vbox_set_param(w, VBOX_PARAM_THREADS, 1);
  vbox_set_param(w, VBOX_PARAM_DT, dt);
  vbox_material m{kRho, 0.0, 0.0, 0.0, 0.0, kG, kNu, VBOX_MODEL_HERTZ};
  vbox_set_default_material(w, &m);
  uint64_t a = 0, b = 0;
  vbox_add_particle(w, 0.0, 0.0, kR, -1, &a);
  vbox_add_particle(w, 2.0 * kR + 1.0, 0.0, kR, -1, &b);
  vbox_selection sa{&a, 1, nullptr, nullptr}, sb{&b, 1, nullptr, nullptr};
  vbox_set_velocity(w, &sa, VBOX_VEL_X | VBOX_VEL_Y, kV, 0.0, 0.0);
  vbox_set_velocity(w, &sb, VBOX_VEL_X | VBOX_VEL_Y, -kV, 0.0, 0.0);
  double previous = -1.0, start = -1.0, end = -1.0;
  for (int n = 0; n < 1000000 && end < 0.0; ++n) {
    vbox_particle_view v;
    vbox_particles_view(w, &v);
    double overlap = 2.0 * kR - std::fabs(v.x[1] - v.x[0]);
    double t = vbox_time(w);
    if (n > 0 && previous <= 0.0 && overlap > 0.0)
      start = t - dt * overlap / (overlap - previous);
    if (start >= 0.0 && previous > 0.0 && overlap <= 0.0)
      end = t - dt * overlap / (overlap - previous);
    previous = overlap;
    if (vbox_cycle(w, 1) != VBOX_OK)
      break;
  }
  vbox_destroy(w);
  return end - start;
}

TEST(ImpactConvergence, ContactTimeErrorIsSecondOrderInDt) {
  const double exact = exactContactTime();
  EXPECT_NEAR(exact, 0.925963, 5e-7);
  std::vector<double> errors;
  for (double dt : {0.04, 0.02, 0.01, 0.005})
    errors.push_back(std::fabs(engineContactTime(dt) - exact));
  for (std::size_t i = 1; i < errors.size(); ++i) {
    double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_GT(order, 1.7) << "halving " << i;
    EXPECT_LT(order, 2.3) << "halving " << i;
  }
  EXPECT_LT(errors.back() / exact, 2e-5); // DT 0.005 s: 217 steps per contact
}

} // namespace
