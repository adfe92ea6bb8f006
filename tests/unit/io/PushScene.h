// The manual's push.py (chapter 3) at a chosen scale, built on the engine's World directly, for
// the picture test and the docs picture: GEN, settle under gravity, DEL above a height, settle,
// elastic bonds, strata colours, then a wall pushes (PRINT/VTK/PS at intervals of its travel).
#pragma once

#include "draw/FrameDrawing.h"
#include "engine/World.h"
#include "generate/GenPlacement.h"
#include "io/AtomicFile.h"
#include "io/DatFile.h"
#include "io/VtkWriter.h"
#include "io/WorldFrame.h"
#include "stability/CriticalTimeStep.h"

#include <cstdio>
#include <string>

namespace vbox::test {

struct PushSceneSize {
  double width = 40000;        ///< m, between the side walls (push.py: 40 km)
  double fillHeight = 10000;   ///< GEN rectangle height
  double keepHeight = 4000;    ///< DEL RANGE y above this
  double r1 = 60, r2 = 80;     ///< RAD DISCRETE
  std::uint64_t settleSteps = 5000, equilibrateSteps = 1000;
  double wallSpeed = 2.0;      ///< m/s
  double push = 10000;         ///< IMPLE XMOVE, m
  double outputEvery = 1000;   ///< PRINT/VTK/PS interval of wall travel, m
  std::string outDir;          ///< "": no files
};

/// The strata colours of push.py, bottom to top, one per keepHeight/8.
inline constexpr int kPushStrata[8] = {0, 1, 2, 3, 5, 6, 7, 8};

inline bool pushSceneOutputs(const World &w, const PushSceneSize &s, io::PvdCollection *pvd) {
  if (s.outDir.empty())
    return true;
  const std::pair<std::int32_t, int> colours[] = {{0, 5}, {1, 7}, {2, 3}};
  io::WorldFrame view(w, colours);
  draw::PlotOptions o;
  o.xmax = s.width;
  o.ymax = s.keepHeight * 2;
  o.majorLocator = s.width >= 20000 ? 10000 : 1000;
  o.minorLocator = o.majorLocator / 10;
  o.bondPlot = false;
  io::IoStatus st = io::writeDat(view.frame(), io::datFileName(s.outDir, w.step()));
  if (st.ok())
    st = pvd->addFrame(view.frame());
  if (st.ok())
    st = draw::drawFrameToFile(view.frame(), o, draw::ImageFormat::Ps,
                               io::steppedFileName(s.outDir, "all_", w.step(), ".ps"));
  if (!st.ok())
    std::fprintf(stderr, "error: %s\n", st.message().c_str());
  return st.ok();
}

inline bool engineOk(const World &w, Status st) {
  if (st != Status::Ok)
    std::fprintf(stderr, "engine: %s\n", w.lastError().c_str());
  return st == Status::Ok;
}

/// Everything before the IMPLE: GEN, settle, DEL, settle, bonds, colours, wall friction.
/// False (with the engine's message on stderr) if a step fails.
inline bool settlePushScene(World &w, const PushSceneSize &s, io::PvdCollection &pvd) {
  auto ok = [&](Status st) { return engineOk(w, st); };
  if (!ok(w.setBox(0, 0, s.width + 1000, s.fillHeight + 1000)) ||
      !ok(w.createWall(0, 0, 10, s.width, 10, 0, 0, 0)) ||
      !ok(w.createWall(1, 10, s.fillHeight, 10, 10, 0, 0, 0)) ||
      !ok(w.createWall(2, s.width, 10, s.width, s.fillHeight, 0, 0, 0)) || !ok(w.setDisk(false)))
    return false;
  Material m;
  m.density = 2.5e3;
  m.fric = 0.0;
  m.shear = 2.9e9;
  m.poiss = 0.2;
  m.damp = 0.4;
  m.model = VBOX_MODEL_HERTZ;
  w.setDefaultMaterial(m);
  Random random;
  GenRequest gen;
  gen.num = 100000000;
  gen.radii = {s.r1, s.r2};
  gen.xMin = 10;
  gen.xMax = s.width;
  gen.yMin = 10;
  gen.yMax = s.fillHeight;
  GenResult placed = placeParticles(gen, ExistingDisks{}, random);
  std::int32_t group = w.particles().groupIndex("ball_rand");
  for (size_t k = 0; k < placed.x.size(); ++k) {
    std::uint64_t id = 0;
    if (!ok(w.addParticle(placed.x[k], placed.y[k], placed.r[k], group, &id)))
      return false;
  }
  // push.py's 0.05 s is a quarter of the Rayleigh step of its smallest particle.
  double dt = 0.26 * stability::rayleighTimeStep(std::min(s.r1, s.r2), m.density, m.shear, m.poiss);
  if (!ok(w.setTimeStep(dt)) || !ok(w.setGravity(0, -9.8)) || !ok(w.cycle(s.settleSteps)))
    return false;
  Selection above;
  for (std::uint32_t i = 0; i < w.particles().size(); ++i)
    if (w.particles().y[i] > s.keepHeight)
      above.push_back(i);
  if (!ok(w.deleteParticles(above)) || !ok(w.cycle(s.equilibrateSteps)))
    return false;
  Selection all(w.particles().size());
  for (std::uint32_t i = 0; i < all.size(); ++i)
    all[i] = i;
  if (!ok(w.createElasticBonds(all, 2e8, 2e8, 2e7, 4e7, 1e-6, 1.0, true, 0.3)))
    return false;
  for (int layer = 0; layer < 8; ++layer) {
    Selection band;
    double lo = layer * s.keepHeight / 8, hi = (layer + 1) * s.keepHeight / 8;
    for (std::uint32_t i = 0; i < w.particles().size(); ++i)
      if (w.particles().y[i] >= lo && w.particles().y[i] < hi)
        band.push_back(i);
    if (!ok(w.setColour(band, kPushStrata[layer])))
      return false;
  }
  for (std::int32_t id = 0; id < 3; ++id)
    if (!ok(w.setWallProperties(id, kFric, 0, 0, 0.3)))
      return false;
  return pushSceneOutputs(w, s, &pvd);
}

/// The IMPLE: wall 1 moves s.push at s.wallSpeed, with outputs every s.outputEvery.
inline bool pushPushScene(World &w, const PushSceneSize &s, io::PvdCollection &pvd) {
  auto ok = [&](Status st) { return engineOk(w, st); };
  if (!ok(w.setWallVelocity(1, s.wallSpeed, 0)))
    return false;
  for (double moved = 0; moved < s.push - 1e-9; moved += s.outputEvery)
    if (!ok(w.runUntilWallMoved(1, std::min(s.outputEvery, s.push - moved), 0)) || !pushSceneOutputs(w, s, &pvd))
      return false;
  return true;
}

} // namespace vbox::test
