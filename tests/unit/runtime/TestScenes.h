// Small scene builders shared by the engine tests (particles by stable id, materials).
#ifndef VBOX_TESTS_UNIT_RUNTIME_TESTSCENES_H
#define VBOX_TESTS_UNIT_RUNTIME_TESTSCENES_H

#include "engine/World.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace vbox::test {

/// Whether two arrays hold the same values bit for bit (NaNs and signed zeros included).
template <typename T> bool sameBits(const std::vector<T> &a, const std::vector<T> &b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

inline Material linear(double density, double kn, double ks, double fric = 0.0,
                       double damp = 0.0) {
  Material m;
  m.density = density;
  m.kn = kn;
  m.ks = ks;
  m.fric = fric;
  m.damp = damp;
  m.model = VBOX_MODEL_LINEAR;
  return m;
}

inline Material hertz(double density, double shear, double poiss, double fric = 0.0,
                      double damp = 0.0) {
  Material m;
  m.density = density;
  m.shear = shear;
  m.poiss = poiss;
  m.fric = fric;
  m.damp = damp;
  m.model = VBOX_MODEL_HERTZ;
  return m;
}

/// One thread: exact-value tests on a shared machine, with no spinning threads.
inline void runOnOneThread(World &w) {
  ExecutionPlan plan;
  plan.threads = 1;
  w.setPlan(plan);
}

/// Add a ball with material m; returns its stable id.
inline uint64_t addBall(World &w, double x, double y, double r, const Material &m) {
  w.setDefaultMaterial(m);
  uint64_t id = 0;
  EXPECT_EQ(w.addParticle(x, y, r, -1, &id), Status::Ok) << w.lastError();
  return id;
}

/// Current index of a stable id (the engine may re-sort).
inline std::size_t at(const World &w, uint64_t id) {
  int64_t i = w.particles().indexOfId(id);
  EXPECT_GE(i, 0);
  return static_cast<std::size_t>(i);
}

inline Selection only(const World &w, uint64_t id) { return {static_cast<uint32_t>(at(w, id))}; }

inline Selection all(const World &w) {
  Selection s(w.particles().size());
  for (uint32_t i = 0; i < s.size(); ++i)
    s[i] = i;
  return s;
}

/// An open box from (0, 0): wall 0 the floor, 1 the left side, 2 the right side, each of
/// normal and shear stiffness k (N/m) and friction fric.
inline void openBox(World &w, double width, double height, double k, double fric) {
  ASSERT_EQ(w.createWall(0, 0.0, 0.0, width, 0.0, k, k, fric), Status::Ok);
  ASSERT_EQ(w.createWall(1, 0.0, height, 0.0, 0.0, k, k, fric), Status::Ok);
  ASSERT_EQ(w.createWall(2, width, 0.0, width, height, k, k, fric), Status::Ok);
}

/// nx x ny balls of material m in staggered rows: ball (i, j) at x = 1 + 1.1 i + 0.3 (j mod 2),
/// y = y0 + dy j (m), of radius radiusOf(i, j).
template <typename RadiusOf>
void addStaggeredRows(World &w, int nx, int ny, double y0, double dy, const Material &m,
                      RadiusOf radiusOf) {
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      addBall(w, 1.0 + 1.1 * i + 0.3 * (j % 2), y0 + dy * j, radiusOf(i, j), m);
}

/// A radius of 0.4-0.5 m for ball (i, j), scattered over the lattice without a pattern the
/// chunks or the grid could line up with.
inline double jitteredRadius(int i, int j) {
  return 0.4 + 0.1 * static_cast<double>((i * 7919 + j * 104729) % 13) / 12.0;
}

// Balls dropped into a walled box: floor, left and right walls; `radii` radii from 0.45 m in
// steps of 0.05 m.
inline void boxOfBalls(World &w, const Material &m, int nx, int ny, int radii = 3) {
  openBox(w, 20.0, 30.0, 1e7, m.fric);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      addBall(w, 1.0 + 1.2 * i + 0.1 * (j % 2), 1.0 + 1.3 * j, 0.45 + 0.05 * ((i + j) % radii),
              m);
  ASSERT_EQ(w.setGravity(0.0, -9.8), Status::Ok);
}

} // namespace vbox::test

#endif
