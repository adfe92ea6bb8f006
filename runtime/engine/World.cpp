// The DEM world: commands, bonds, the step loop (PHYSICS.md §2.1), list rebuilds, re-sorting,
// box removal, the energy ledger and the instability guard.
#include "engine/World.h"

#include "contact/ElasticBond.h"
#include "engine/ParallelFor.h"
#include "integrate/InstabilityGuard.h"
#include "neighbour/CellGrid.h"
#include "stability/CriticalTimeStep.h"
#include "stability/PackTimeStep.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>

namespace vbox {

/// The last good state, restored before the instability hook writes its checkpoint.
struct World::GoodState {
  ParticleStore p;
  Walls walls;
  BondTable bonds;
  VerletList list;
  EnergyLedger ledger;
  uint64_t step = 0, removed = 0;
  double time = 0.0;
};

namespace {
constexpr uint64_t kGoodStateEvery = 1000; // steps between last-good-state copies
constexpr uint64_t kKineticGrowthSteps = 20;
// Steps the deep-contact tracking goes on after the last fast-closing deep contact, so that
// the deepest overlap of an impact (reached when it stops closing) is seen.
constexpr uint64_t kDeepTrackingSteps = 50;
// A kernel chunk's work per particle and per pair or wall entry of its rows (placeChunks).
constexpr uint64_t kParticleWork = 2, kEntryWork = 3;

bool finite(double v) { return std::isfinite(v); }

// The largest vx^2 + vy^2 of particles [begin, end), NaN if one is NaN: a maximum taken on the
// bits, which order non-negative doubles as their values (and a NaN above +inf), so that g++
// vectorises it without fast-math.
double largestSpeed2(const double *vx, const double *vy, uint64_t begin, uint64_t end) {
  uint64_t most = 0;
  for (uint64_t i = begin; i < end; ++i) {
    double s = vx[i] * vx[i] + vy[i] * vy[i];
    uint64_t bits;
    std::memcpy(&bits, &s, sizeof bits);
    most = bits > most ? bits : most;
  }
  double s;
  std::memcpy(&s, &most, sizeof s);
  return s;
}

/// Overlap of a ball (centre x, y, radius r) with wall segment w from its active side (<= 0:
/// no contact), and the unit normal from the wall to the ball.
double segmentOverlap(double x, double y, double r, const WallSegment &w, double *nx, double *ny) {
  double rx = x - w.x1, ry = y - w.y1;
  if (-rx * w.ey + ry * w.ex <= 0.0)
    return 0.0; // the passive side: the wall never pushes from there
  double tau = std::clamp(rx * w.ex + ry * w.ey, 0.0, w.len);
  double dx = rx - tau * w.ex, dy = ry - tau * w.ey;
  double d = std::sqrt(dx * dx + dy * dy);
  *nx = d > 0.0 ? dx / d : -w.ey;
  *ny = d > 0.0 ? dy / d : w.ex;
  return r - d;
}

uint64_t spreadBits(uint32_t v) {
  uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}
} // namespace

World::World() = default;

Status World::fail(Status s, std::string message) {
  error_ = std::move(message);
  return s;
}

Status World::setBox(double xmin, double ymin, double xmax, double ymax) {
  if (!(finite(xmin) && finite(ymin) && finite(xmax) && finite(ymax)) || xmax <= xmin ||
      ymax <= ymin)
    return fail(Status::InvalidInput, "BOX needs finite corners with xmax > xmin and ymax > ymin");
  box_[0] = xmin;
  box_[1] = ymin;
  box_[2] = xmax;
  box_[3] = ymax;
  hasBox_ = true;
  return Status::Ok;
}

Status World::createWall(int32_t id, double x1, double y1, double x2, double y2, double kn,
                         double ks, double fric) {
  if (!(finite(x1) && finite(y1) && finite(x2) && finite(y2) && finite(kn) && finite(ks) &&
        finite(fric)) || kn < 0.0 || ks < 0.0 || fric < 0.0)
    return fail(Status::InvalidInput, "WALL needs finite nodes and non-negative KN, KS, FRIC");
  if (walls_.find(id) >= 0)
    return fail(Status::InvalidInput, "WALL ID " + std::to_string(id) + " already exists");
  if (!walls_.create(id, x1, y1, x2, y2, kn, ks, fric))
    return fail(Status::InvalidInput, "WALL ID " + std::to_string(id) + " has two equal nodes");
  listDirty_ = true;
  return Status::Ok;
}

Status World::setWallVelocity(int32_t id, double vx, double vy) {
  int32_t w = walls_.find(id);
  if (w < 0)
    return fail(Status::InvalidInput, "no wall with ID " + std::to_string(id));
  if (!finite(vx) || !finite(vy))
    return fail(Status::InvalidInput, "wall velocity must be finite");
  walls_.segment(w).vx = vx;
  walls_.segment(w).vy = vy;
  return Status::Ok;
}

Status World::setWallProperties(int32_t id, uint32_t mask, double kn, double ks, double fric) {
  int32_t w = walls_.find(id);
  if (w < 0)
    return fail(Status::InvalidInput, "no wall with ID " + std::to_string(id));
  if ((mask & kKn && !(kn >= 0.0 && finite(kn))) || (mask & kKs && !(ks >= 0.0 && finite(ks))) ||
      (mask & kFric && !(fric >= 0.0 && finite(fric))))
    return fail(Status::InvalidInput, "wall KN, KS, FRIC must be finite and non-negative");
  WallSegment &s = walls_.segment(w);
  if (mask & kKn)
    s.kn = kn;
  if (mask & kKs)
    s.ks = ks;
  if (mask & kFric)
    s.fric = fric;
  markEdited();
  return Status::Ok;
}

Status World::setWallNodes(int32_t id, double x1, double y1, double x2, double y2) {
  int32_t w = walls_.find(id);
  if (w < 0)
    return fail(Status::InvalidInput, "no wall with ID " + std::to_string(id));
  if (!(finite(x1) && finite(y1) && finite(x2) && finite(y2)) || (x1 == x2 && y1 == y2))
    return fail(Status::InvalidInput, "wall nodes must be finite and distinct");
  WallSegment &s = walls_.segment(w);
  s.x1 = x1;
  s.y1 = y1;
  s.x2 = x2;
  s.y2 = y2;
  double dx = x2 - x1, dy = y2 - y1;
  s.len = std::sqrt(dx * dx + dy * dy);
  s.ex = dx / s.len;
  s.ey = dy / s.len;
  walls_.linkPartners();
  listDirty_ = true;
  markEdited();
  return Status::Ok;
}

Status World::addParticle(double x, double y, double r, int32_t group, uint64_t *stableId) {
  if (!finite(x) || !finite(y) || !finite(r) || r <= 0.0)
    return fail(Status::InvalidInput, "a particle needs a finite position and a radius > 0");
  if (hasBox_ && (x < box_[0] || x > box_[2] || y < box_[1] || y > box_[3])) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "particle at (%g, %g) lies outside BOX (%g, %g)-(%g, %g)", x,
                  y, box_[0], box_[1], box_[2], box_[3]);
    return fail(Status::InvalidInput, buf);
  }
  std::size_t i = p_.add(x, y, r, defaultMaterial_, group, params_.disk);
  if (stableId)
    *stableId = p_.id[i];
  listDirty_ = true;
  markEdited();
  return Status::Ok;
}

Status World::setMaterial(const Selection &sel, uint32_t mask, const Material &m) {
  auto bad = [](double v) { return !finite(v) || v < 0.0; };
  if ((mask & kDensity && bad(m.density)) || (mask & kFric && bad(m.fric)) ||
      (mask & kKn && bad(m.kn)) || (mask & kKs && bad(m.ks)) ||
      (mask & kShear && bad(m.shear)))
    return fail(Status::InvalidInput, "PROP values must be finite and non-negative");
  if (mask & kDamp && (bad(m.damp) || m.damp >= 1.0))
    return fail(Status::InvalidInput, "DAMP must lie in [0, 1)");
  if (mask & kPoiss && (!finite(m.poiss) || m.poiss < 0.0 || m.poiss >= 0.5))
    return fail(Status::InvalidInput, "POISS must lie in [0, 0.5)");
  for (uint32_t i : sel) {
    Material cur = p_.materialOf(i);
    if (mask & kDensity) cur.density = m.density;
    if (mask & kFric) cur.fric = m.fric;
    if (mask & kDamp) cur.damp = m.damp;
    if (mask & kKn) cur.kn = m.kn;
    if (mask & kKs) cur.ks = m.ks;
    if (mask & kShear) cur.shear = m.shear;
    if (mask & kPoiss) cur.poiss = m.poiss;
    if (mask & kModel) cur.model = m.model;
    p_.setMaterial(i, cur, params_.disk);
  }
  markEdited();
  return Status::Ok;
}

Status World::setColour(const Selection &sel, int colour) {
  if (colour < 0 || colour > 9)
    return fail(Status::InvalidInput, "colour must be 0-9");
  for (uint32_t i : sel)
    p_.colour[i] = static_cast<uint8_t>(colour);
  return Status::Ok;
}

Status World::setGroup(const Selection &sel, int32_t group) {
  if (group < -1 || group >= static_cast<int32_t>(p_.groupNames().size()))
    return fail(Status::InvalidInput, "unknown group index " + std::to_string(group));
  for (uint32_t i : sel)
    p_.group[i] = group;
  return Status::Ok;
}

Status World::fix(const Selection &sel, uint8_t flags) {
  for (uint32_t i : sel)
    p_.fixFlags[i] |= flags & (VBOX_FIX_X | VBOX_FIX_Y | VBOX_FIX_SPIN);
  return Status::Ok;
}

Status World::free(const Selection &sel, uint8_t flags) {
  for (uint32_t i : sel)
    p_.fixFlags[i] &= static_cast<uint8_t>(~flags);
  return Status::Ok;
}

Status World::setVelocity(const Selection &sel, uint32_t mask, double vx, double vy,
                          double spin) {
  if (!finite(vx) || !finite(vy) || !finite(spin))
    return fail(Status::InvalidInput, "velocities must be finite");
  for (uint32_t i : sel) {
    if (mask & 1u) p_.vx[i] = vx;
    if (mask & 2u) p_.vy[i] = vy;
    if (mask & 4u) p_.spin[i] = spin;
  }
  markEdited();
  return Status::Ok;
}

Status World::deleteParticles(const Selection &sel) {
  std::vector<uint8_t> drop(p_.size(), 0);
  for (uint32_t i : sel)
    drop[i] = 1;
  std::vector<uint32_t> keep;
  for (uint32_t i = 0; i < p_.size(); ++i)
    if (!drop[i])
      keep.push_back(i);
  applyOrder(keep);
  markEdited();
  return Status::Ok;
}

Status World::setTimeStep(double dt) {
  if (!finite(dt) || dt <= 0.0)
    return fail(Status::InvalidInput, "DT must be a finite time step > 0 s");
  params_.dt = dt;
  params_.frac = 0.0;
  return Status::Ok;
}

Status World::setTimeFraction(double frac) {
  if (!finite(frac) || frac <= 0.0 || frac > 1.0)
    return fail(Status::InvalidInput, "FRAC must lie in (0, 1]");
  params_.frac = frac;
  return Status::Ok;
}

double World::wallOverlap(std::size_t i, const WallSegment &w, double *nx, double *ny) const {
  return segmentOverlap(p_.x[i], p_.y[i], p_.radius[i], w, nx, ny);
}

// The springs of each contact come from stability::ballBallSprings / ballWallSprings, the
// functions the checker's pack estimate (estimatePack) sums too.
std::vector<stability::StiffnessSum> World::stiffnessSums() const {
  syncPairState();
  const std::size_t n = p_.size();
  auto particle = [&](std::size_t i) {
    stability::PackParticle q;
    q.radius = p_.radius[i];
    q.model = p_.model[i] == VBOX_MODEL_HERTZ ? stability::ContactModel::Hertz
                                              : stability::ContactModel::Linear;
    q.kn = p_.kn[i];
    q.ks = p_.ks[i];
    q.shear = p_.shear[i];
    q.poiss = p_.poiss[i];
    q.fric = p_.fric[i];
    return q;
  };
  std::vector<stability::StiffnessSum> sum(n);
  std::vector<uint8_t> touched(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (uint32_t k = list_.pairOffset[i]; k < list_.pairOffset[i + 1]; ++k) {
      uint32_t j = list_.pairJ[k];
      double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i];
      double u = p_.radius[i] + p_.radius[j] - std::sqrt(dx * dx + dy * dy);
      int32_t b = list_.pairBond[k];
      const BondParams *bond = b >= 0 && !bonds_.hot[b].broken ? &bonds_.paramsOf(b) : nullptr;
      if (u <= 0.0 && !bond)
        continue;
      stability::PackBond packBond;
      if (bond) {
        packBond.kind = bond->kind == VBOX_BOND_CONTACT ? stability::BondKind::Contact
                                                         : stability::BondKind::Elastic;
        packBond.knA = bond->knA;
        packBond.ksA = bond->ksA;
        packBond.knI = bond->knI;
      }
      stability::ContactSprings c =
          stability::ballBallSprings(particle(i), particle(j), u, bond ? &packBond : nullptr);
      stability::addContactStiffness(sum[i], c.kn, c.ks, p_.radius[i] - 0.5 * u, c.bend);
      stability::addContactStiffness(sum[j], c.kn, c.ks, p_.radius[j] - 0.5 * u, c.bend);
      touched[i] = touched[j] = 1;
    }
  const std::vector<WallSegment> &segs = walls_.segments();
  const auto wallMode = static_cast<stability::HertzWallMode>(params_.hertzWallMode);
  for (std::size_t i = 0; i < n; ++i)
    for (uint32_t e = list_.wallOffset[i]; e < list_.wallOffset[i + 1]; ++e) {
      const WallSegment &w = segs[list_.wallIndex[e]];
      double nx, ny;
      double u = wallOverlap(i, w, &nx, &ny);
      if (u <= 0.0)
        continue;
      stability::PackWall wall;
      wall.kn = w.kn;
      wall.ks = w.ks;
      wall.fric = w.fric;
      stability::ContactSprings c = stability::ballWallSprings(particle(i), wall, u, wallMode);
      stability::addContactStiffness(sum[i], c.kn, c.ks, p_.radius[i] - 0.5 * u);
      touched[i] = 1;
    }
  double g = std::sqrt(params_.gx * params_.gx + params_.gy * params_.gy);
  for (std::size_t i = 0; i < n; ++i) {
    if (touched[i])
      continue;
    double u = 0.01 * p_.radius[i];
    if (p_.model[i] == VBOX_MODEL_HERTZ && g > 0.0) {
      double r = p_.radius[i];
      stability::HertzContact c{stability::hertzNormalCoefficient(r, p_.shear[i], p_.poiss[i]), r,
                                p_.shear[i], p_.poiss[i]};
      u = stability::hertzOverlapAtForce(c, p_.mass[i] * g);
    }
    // A like partner: the particle against a copy of itself.
    stability::ContactSprings c = stability::ballBallSprings(particle(i), particle(i), u, nullptr);
    stability::addContactStiffness(sum[i], c.kn, c.ks, p_.radius[i]);
  }
  return sum;
}

double World::criticalTimeStep() {
  if (listDirty_)
    rebuildLists();
  std::vector<stability::StiffnessSum> sum = stiffnessSums();
  double best = INFINITY;
  for (std::size_t i = 0; i < sum.size(); ++i)
    best = std::min(best, stability::particleCriticalStep(p_.mass[i], p_.inertia[i], sum[i]));
  return best;
}

double World::smallestRadius() const {
  double smallest = INFINITY;
  for (double r : p_.radius)
    smallest = std::min(smallest, r);
  return smallest;
}

double World::movingWallTimeStep() const {
  const double minRadius = smallestRadius();
  double best = INFINITY;
  for (const WallSegment &w : walls_.segments())
    best = std::min(best, stability::wallSpeedTimeStep(std::hypot(w.vx, w.vy), minRadius));
  return best;
}

double World::guaranteedStep(std::size_t i, const stability::StiffnessSum &sum) const {
  return stability::kGuaranteedFactor * stability::localDampingFactor(p_.damp[i]) *
         stability::particleCriticalStep(p_.mass[i], p_.inertia[i], sum);
}

StepLimits World::stepLimits() {
  if (listDirty_)
    rebuildLists();
  std::vector<stability::StiffnessSum> sum = stiffnessSums();
  double best = INFINITY;
  for (std::size_t i = 0; i < sum.size(); ++i)
    best = std::min(best, guaranteedStep(i, sum[i]));
  return {best * stability::kPackFactor / stability::kGuaranteedFactor, best};
}

Status World::setGravity(double gx, double gy) {
  if (!finite(gx) || !finite(gy))
    return fail(Status::InvalidInput, "GRAVITY must be finite");
  params_.gx = gx;
  params_.gy = gy;
  markEdited();
  return Status::Ok;
}

Status World::setDisk(bool disk) {
  params_.disk = disk;
  p_.updateMassAll(disk);
  markEdited();
  return Status::Ok;
}

Status World::setHertzWallMode(unsigned mode) {
  if (mode > VBOX_HERTZ_WALL_C)
    return fail(Status::InvalidInput, "hertz wall mode must be A, B or C");
  params_.hertzWallMode = mode;
  markEdited();
  return Status::Ok;
}

Status World::setBondSection(int slab) {
  if (slab < -1 || slab > 1)
    return fail(Status::InvalidInput, "bond section must be -1 (follow SET DISK), 0 or 1");
  params_.bondSlab = slab;
  return Status::Ok;
}

// --- bonds -------------------------------------------------------------------------------

// The one-sided creation rule of PHYSICS §7.2: bond A-B iff d <= (RA + RB) rext + tolerate,
// both balls selected, ball-ball only. make(table, k) fills the parameters of the table's bond k.
template <typename MakeBond>
Status World::createBonds(const Selection &sel, double tolerate, double rext, MakeBond &&make) {
  if (!finite(tolerate) || tolerate < 0.0 || !finite(rext) || rext <= 0.0)
    return fail(Status::InvalidInput, "TOLERATE must be >= 0 and REXT > 0");
  syncPairState(); // the bond table's order changes; the lists are rebuilt
  std::vector<uint8_t> in(p_.size(), 0);
  double rMax = 0.0;
  for (uint32_t i : sel) {
    in[i] = 1;
    rMax = std::max(rMax, p_.radius[i]);
  }
  CellGrid grid;
  grid.build(p_.x.data(), p_.y.data(), p_.size(), 2.0 * rMax * rext + tolerate);
  BondTable fresh;
  for (uint32_t i = 0; i < p_.size(); ++i) {
    if (!in[i])
      continue;
    int64_t cx = grid.pointCellX(i), cy = grid.pointCellY(i);
    for (int64_t gy = std::max<int64_t>(0, cy - 1); gy <= std::min(grid.ny() - 1, cy + 1); ++gy)
      for (int64_t gx = std::max<int64_t>(0, cx - 1); gx <= std::min(grid.nx() - 1, cx + 1); ++gx)
        for (const uint32_t *it = grid.begin(gx, gy); it != grid.end(gx, gy); ++it) {
          uint32_t j = *it;
          if (j <= i || !in[j])
            continue;
          double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i];
          double reach = (p_.radius[i] + p_.radius[j]) * rext + tolerate;
          if (dx * dx + dy * dy > reach * reach)
            continue;
          int64_t b = bonds_.find(i, j);
          if (b < 0)
            fresh.append(i, j);
          Status s = b >= 0 ? make(bonds_, static_cast<std::size_t>(b))
                            : make(fresh, fresh.size() - 1);
          if (s != Status::Ok)
            return s;
        }
  }
  bonds_.append(fresh);
  bonds_.sortByEnds();
  listDirty_ = true;
  markEdited();
  return Status::Ok;
}

Status World::createContactBonds(const Selection &sel, double fnc, double fsc, double tolerate,
                                 double rext) {
  if (!finite(fnc) || !finite(fsc) || fnc < 0.0 || fsc < 0.0)
    return fail(Status::InvalidInput, "N_BOND and S_BOND must be finite forces >= 0 N");
  return createBonds(sel, tolerate, rext, [&](BondTable &t, std::size_t k) {
    const BondCold &c = t.cold[k];
    if (p_.model[c.a] == VBOX_MODEL_HERTZ || p_.model[c.b] == VBOX_MODEL_HERTZ)
      return fail(Status::InvalidInput,
                  "contact bonds (N_BOND/S_BOND) need the linear model; the Hertz model "
                  "carries no tension (PHYSICS.md 5.4): use EBMOD/GBMOD elastic bonds");
    BondParams &law = t.remakeAs(k, VBOX_BOND_CONTACT);
    law.fnc = fnc;
    law.fsc = fsc;
    return Status::Ok;
  });
}

Status World::createElasticBonds(const Selection &sel, double eb, double gb, double sigc,
                                 double tauc, double tolerate, double rext, bool setFric,
                                 double fric) {
  if (!finite(eb) || !finite(gb) || !finite(sigc) || !finite(tauc) || eb <= 0.0 || gb <= 0.0 ||
      sigc < 0.0 || tauc < 0.0)
    return fail(Status::InvalidInput,
                "EBMOD and GBMOD must be > 0 Pa, TSTRENGTH and SSTRENGTH >= 0 Pa");
  if (setFric && (!finite(fric) || fric < 0.0))
    return fail(Status::InvalidInput, "FRIC must be >= 0");
  bool slab = params_.slabBonds();
  Status s = createBonds(sel, tolerate, rext, [&](BondTable &t, std::size_t k) {
    BondParams &law = t.remakeAs(k, VBOX_BOND_ELASTIC);
    BondCold &c = t.cold[k];
    elasticBondSprings(&law, &c, slab, p_.radius[c.a], p_.radius[c.b], eb, gb);
    elasticBondStrengths(&law, &c, sigc, tauc);
    return Status::Ok;
  });
  if (s == Status::Ok && setFric)
    for (uint32_t i : sel)
      p_.fric[i] = fric;
  return s;
}

Status World::breakBonds(const Selection &sel) {
  syncPairState();
  std::vector<uint8_t> in(p_.size(), 0);
  for (uint32_t i : sel)
    in[i] = 1;
  for (std::size_t k = 0; k < bonds_.size(); ++k) {
    BondState &b = bonds_.hot[k];
    if (!b.broken && in[bonds_.cold[k].a] && in[bonds_.cold[k].b]) {
      b.broken = 1;
      b.fn = b.fs = b.m = 0.0;
    }
  }
  slotsStale_ = true;
  markEdited();
  return Status::Ok;
}

uint64_t World::intactBondCount() const { return bonds().intactCount(); }

double World::top(const Selection *sel) const {
  double best = 0.0;
  bool any = false;
  auto consider = [&](std::size_t i) {
    double t = p_.y[i] + p_.radius[i];
    best = any ? std::max(best, t) : t;
    any = true;
  };
  if (sel)
    for (uint32_t i : *sel)
      consider(i);
  else
    for (std::size_t i = 0; i < p_.size(); ++i)
      consider(i);
  return best;
}

uint64_t World::brokenBondCount() const { return bonds_.size() - intactBondCount(); }

// --- configuration -----------------------------------------------------------------------

uint32_t World::features() const {
  syncPairState();
  uint32_t f = VBOX_FEAT_LEDGER;
  if (params_.gx != 0.0 || params_.gy != 0.0)
    f |= VBOX_FEAT_GRAVITY;
  if (walls_.size() > 0)
    f |= VBOX_FEAT_WALLS;
  bool uniform = p_.size() > 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    f |= p_.model[i] == VBOX_MODEL_HERTZ ? VBOX_FEAT_HERTZ : VBOX_FEAT_LINEAR;
    if (p_.damp[i] > 0.0)
      f |= VBOX_FEAT_DAMPING;
    if (p_.fixFlags[i])
      f |= VBOX_FEAT_FIXITIES;
    if (uniform && i > 0)
      uniform = p_.fric[i] == p_.fric[0] && p_.damp[i] == p_.damp[0] && p_.kn[i] == p_.kn[0] &&
                p_.ks[i] == p_.ks[0] && p_.shear[i] == p_.shear[0] &&
                p_.poiss[i] == p_.poiss[0] && p_.model[i] == p_.model[0];
  }
  if (uniform)
    f |= VBOX_FEAT_UNIFORM_MATERIAL;
  for (std::size_t k = 0; k < bonds_.size(); ++k)
    if (!bonds_.hot[k].broken)
      f |= bonds_.kind(k) == VBOX_BOND_CONTACT ? VBOX_FEAT_CONTACT_BONDS : VBOX_FEAT_ELASTIC_BONDS;
  return f;
}

KernelConfig World::kernelConfig() const {
  KernelConfig c{};
  c.features = features();
  c.hertzWallMode = params_.hertzWallMode;
  c.chunkSize = chunkGranule();
  c.dt = params_.dt;
  c.gx = params_.gx;
  c.gy = params_.gy;
  if ((c.features & VBOX_FEAT_UNIFORM_MATERIAL) && p_.size() > 0) {
    c.fric = p_.fric[0];
    c.damp = p_.damp[0];
    c.kn = p_.kn[0];
    c.ks = p_.ks[0];
    c.shear = p_.shear[0];
    c.poiss = p_.poiss[0];
    c.model = p_.model[0];
  }
  return c;
}

void World::setStepKernels(uint32_t supported, vbox_chunk_kernel forces,
                           vbox_chunk_kernel integrate) {
  specialisedFeatures_ = supported;
  specialisedForces_ = forces;
  specialisedIntegrate_ = integrate;
}

Status World::validateForCycle() {
  if (!(params_.dt > 0.0) && !(params_.frac > 0.0))
    return fail(Status::InvalidInput, "no time step: SET DT (or FRAC) before CYC");
  bool linear = false, hertz = false;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    char buf[240];
    if (!(p_.density[i] > 0.0)) {
      std::snprintf(buf, sizeof buf,
                    "particle id %llu has no density: PROP DENSITY before CYC",
                    static_cast<unsigned long long>(p_.id[i]));
      return fail(Status::InvalidInput, buf);
    }
    if (p_.model[i] == VBOX_MODEL_HERTZ) {
      hertz = true;
      if (!(p_.shear[i] > 0.0)) {
        std::snprintf(buf, sizeof buf, "Hertz particle id %llu needs SHEAR > 0",
                      static_cast<unsigned long long>(p_.id[i]));
        return fail(Status::InvalidInput, buf);
      }
    } else {
      linear = true;
      if (!(p_.kn[i] > 0.0)) {
        std::snprintf(buf, sizeof buf, "linear particle id %llu needs KN > 0",
                      static_cast<unsigned long long>(p_.id[i]));
        return fail(Status::InvalidInput, buf);
      }
    }
  }
  if (linear && hertz)
    return fail(Status::InvalidInput,
                "Hertz and linear particles are mixed; PFC 4.0 forbids mixing the models "
                "(PHYSICS.md 5.4): give all particles the same model");
  return Status::Ok;
}

// --- ordering, lists, box ----------------------------------------------------------------

void World::applyOrder(const std::vector<uint32_t> &order) {
  dropSlices(); // the history is re-keyed from the list's pair order
  std::vector<int64_t> oldToNew(p_.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k)
    oldToNew[order[k]] = static_cast<int64_t>(k);
  p_.reorder(order);
  list_.remap(oldToNew, order.size());
  bonds_.remap(oldToNew);
  listDirty_ = true;
}

void World::resortMorton() {
  std::size_t n = p_.size();
  if (n < 2)
    return;
  double xmin = p_.x[0], ymin = p_.y[0], rMax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, p_.x[i]);
    ymin = std::min(ymin, p_.y[i]);
    rMax = std::max(rMax, p_.radius[i]);
  }
  double cell = 2.0 * rMax;
  std::vector<uint64_t> key(n);
  uint64_t keyBits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    auto cx = static_cast<uint32_t>(std::min((p_.x[i] - xmin) / cell, 4.0e9));
    auto cy = static_cast<uint32_t>(std::min((p_.y[i] - ymin) / cell, 4.0e9));
    key[i] = spreadBits(cx) | (spreadBits(cy) << 1);
    keyBits |= key[i];
  }
  // The order by (key, index): a stable radix sort of the indices, one counting pass per
  // byte up to the largest key's (three for push_10k's 260 x 40 cells), where a comparison
  // sort of (key, index) pairs took most of the re-sort's own time.
  std::vector<uint32_t> order(n), spare(n);
  std::iota(order.begin(), order.end(), 0u);
  for (unsigned shift = 0; shift < 64 && (keyBits >> shift) != 0; shift += 8) {
    uint32_t start[257] = {};
    for (uint32_t i : order)
      ++start[((key[i] >> shift) & 255) + 1];
    for (int d = 1; d <= 256; ++d)
      start[d] += start[d - 1];
    for (uint32_t i : order)
      spare[start[(key[i] >> shift) & 255]++] = i;
    order.swap(spare);
  }
  bool changed = false;
  for (std::size_t k = 0; k < n; ++k)
    changed |= order[k] != k;
  if (changed)
    applyOrder(order);
}

void World::removeOutsideBox() {
  if (!hasBox_)
    return;
  // The four tests combined with & (no branch per test), so the count below vectorises.
  const double *x = p_.x.data(), *y = p_.y.data();
  const double x0 = box_[0], y0 = box_[1], x1 = box_[2], y1 = box_[3];
  auto inside = [=](std::size_t i) {
    return (x[i] >= x0) & (x[i] <= x1) & (y[i] >= y0) & (y[i] <= y1);
  };
  // Every list build asks, and the answer is nearly always "none outside": count first.
  const std::size_t n = p_.size();
  std::size_t in = 0;
  for (std::size_t i = 0; i < n; ++i)
    in += inside(i);
  if (in == n)
    return;
  std::vector<uint32_t> keep;
  keep.reserve(in);
  for (uint32_t i = 0; i < p_.size(); ++i)
    if (inside(i))
      keep.push_back(i);
  removed_ += p_.size() - keep.size();
  applyOrder(keep);
  markEdited();
}

void World::rebuildLists() {
  dropSlices(); // the build carries the history over from the list's pair order
  removeOutsideBox();
  if (plan_.resortEvery > 0 && list_.builds() % plan_.resortEvery == 0)
    resortMorton();
  double rMax = 0.0;
  for (double r : p_.radius)
    rMax = std::max(rMax, r);
  walls_.linkPartners();
  skin_ = plan_.skinFactor * rMax;
  list_.build(p_, walls_, bonds_, skin_, plan_.chunkSize, plan_.threads);
  walls_.markBuilt();
  listDirty_ = false;
  placeChunks();
}

uint64_t World::chunkGranule() const {
  return std::gcd(plan_.chunkSize, static_cast<uint64_t>(VBOX_GATHER_BLOCK));
}

bool World::slicedPassCovers(const KernelConfig &cfg) {
  const uint32_t f = cfg.features;
  return (f & VBOX_FEAT_UNIFORM_MATERIAL) && (f & VBOX_FEAT_HERTZ) &&
         cfg.model == VBOX_MODEL_HERTZ && (f & VBOX_FEAT_ELASTIC_BONDS) &&
         !(f & VBOX_FEAT_CONTACT_BONDS);
}

void World::syncPairState() const {
  if (!slotsAhead_)
    return;
  World &self = const_cast<World &>(*this); // the values readers see do not change
  self.slices_.store(self.list_, self.bonds_, plan_.threads);
  slotsAhead_ = false;
}

void World::dropSlices() {
  syncPairState();
  slicesBuilt_ = false;
}

void World::discardSlices() {
  slotsAhead_ = false;
  slicesBuilt_ = false;
}

// Chunks of a fixed particle count left a loop's two static shares unequal (push_10k's 9,891
// particles: 5,120 and 4,771, and 4.6 % more work in the heavier half, measured), and the
// lighter share's thread waited. The chunks now split the work: a step costs about 10 ns per
// particle (integration) and 17 ns per pair or wall entry of its rows (the force kernel;
// thread CPU time per 256 particles of the specialised push_10k), so the work before particle
// i is counted as kParticleWork i + kEntryWork (pairOffset[i] + wallOffset[i]), and chunk c
// starts at the multiple of the granule whose work before is nearest c / count of the whole.
// The granule keeps the gather's blocks whole (VBOX_GATHER_BLOCK divides it, unless the plan's
// chunks are smaller). The layout depends on the lists and the plan only, never on the thread
// count, so every thread count sums the ledger slots of the same chunks in the same order; a
// restored checkpoint's lists give the layout the uninterrupted run had.
void World::placeChunks() {
  dropSlices();
  const uint64_t n = p_.size(), g = chunkGranule();
  const uint64_t granules = (n + g - 1) / g;
  chunkLedger_.assign(granules * VBOX_LEDGER_SLOTS, 0.0);
  chunkStatus_.assign(granules * 2, 0);
  chunkBegin_.assign(1, 0);
  chunkSpeed2_.clear();
  chunkCrossings_.clear();
  if (n == 0)
    return;
  // An even count when there are several: two threads take half of them each (an odd count
  // leaves one chunk to one thread after the others: 5 chunks take 3 chunk times, not 2.5).
  uint64_t count = (n + plan_.chunkSize - 1) / plan_.chunkSize;
  count += count > 1 ? count % 2 : 0;
  auto workBefore = [&](uint64_t k) { // before granule k's first particle
    const uint64_t i = std::min(k * g, static_cast<uint64_t>(n));
    return kParticleWork * i + kEntryWork * (list_.pairOffset[i] + list_.wallOffset[i]);
  };
  const uint64_t total = workBefore(granules);
  for (uint64_t c = 1; c < count; ++c) {
    const uint64_t target = total * c / count;
    // The first granule whose work before reaches the target, or the one before if nearer.
    uint64_t lo = 0, hi = granules;
    while (lo < hi) {
      const uint64_t mid = lo + (hi - lo) / 2;
      if (workBefore(mid) < target)
        lo = mid + 1;
      else
        hi = mid;
    }
    if (lo > 0 && target - workBefore(lo - 1) < workBefore(lo) - target)
      --lo;
    const uint64_t begin = lo * g;
    if (begin > chunkBegin_.back() && begin < n)
      chunkBegin_.push_back(begin);
  }
  chunkBegin_.push_back(n);
  chunkSpeed2_.assign(chunkBegin_.size() - 1, 0.0);
  chunkCrossings_.assign(chunkBegin_.size() - 1, ChunkCrossings{});
  // The lowest chunk with a row that reaches into chunk c: the incoming entries of a particle
  // are in pair order, so its first one has its lowest row. A fused step on a thread team
  // integrates chunk c once the forces of chunks chunkNeeds_[c] .. c are done (stepOnce); on
  // one thread a chunk's integration follows its forces anyway (and without the needs a team
  // waits for chunks 0 .. c), so they are found only for several threads.
  const uint64_t nChunks = chunkBegin_.size() - 1;
  chunkNeeds_.clear();
  if (plan_.threads == 1 || nChunks < 2)
    return;
  chunkNeeds_.resize(nChunks);
  for (uint64_t c = 0; c < nChunks; ++c) {
    uint64_t lowest = chunkBegin_[c];
    for (uint64_t j = chunkBegin_[c]; j < chunkBegin_[c + 1]; ++j)
      if (list_.inOffset[j + 1] > list_.inOffset[j])
        lowest = std::min<uint64_t>(lowest, list_.pairI[list_.inPair[list_.inOffset[j]]]);
    chunkNeeds_[c] = static_cast<uint64_t>(
        std::upper_bound(chunkBegin_.begin(), chunkBegin_.end(), lowest) - chunkBegin_.begin() - 1);
  }
}

Status World::restore(WorldState s) {
  const ParticleStore &p = s.particles;
  const std::size_t n = p.size();
  for (std::size_t size :
       {p.y.size(), p.vx.size(), p.vy.size(), p.spin.size(), p.fx.size(), p.fy.size(),
        p.moment.size(), p.radius.size(), p.mass.size(), p.inertia.size(), p.density.size(),
        p.fric.size(), p.damp.size(), p.kn.size(), p.ks.size(), p.shear.size(), p.poiss.size(),
        p.model.size(), p.colour.size(), p.fixFlags.size(), p.group.size(), p.id.size()})
    if (size != n)
      return fail(Status::InvalidInput, "checkpoint: the particle arrays differ in length");
  for (uint64_t id : p.id)
    if (id >= p.nextId())
      return fail(Status::InvalidInput, "checkpoint: a particle id is not below the next id");
  const std::vector<WallSegment> &segs = s.walls.segments();
  for (const WallSegment &w : segs)
    if (w.partner1 >= static_cast<int32_t>(segs.size()) ||
        w.partner2 >= static_cast<int32_t>(segs.size()) || !(w.len > 0.0))
      return fail(Status::InvalidInput, "checkpoint: a wall is corrupted");
  if (!s.bonds.consistentFor(n))
    return fail(Status::InvalidInput, "checkpoint: the bond table is not sorted pairs a < b");
  bool haveLists = !s.lists.pairOffset.empty();
  if (haveLists && !s.lists.completeRestore(n, s.bonds.size(), segs.size(), s.listBuilds))
    return fail(Status::InvalidInput, "checkpoint: the neighbour lists do not match the particles");
  p_ = std::move(s.particles);
  walls_ = std::move(s.walls);
  bonds_ = std::move(s.bonds);
  list_ = std::move(s.lists);
  discardSlices(); // the restored state replaces the working copy
  params_ = s.params;
  hasBox_ = s.hasBox;
  std::copy(s.box, s.box + 4, box_);
  step_ = s.step;
  time_ = s.time;
  removed_ = s.removed;
  ledger_ = s.ledger;
  double rMax = 0.0;
  for (double r : p_.radius)
    rMax = std::max(rMax, r);
  skin_ = plan_.skinFactor * rMax;
  listDirty_ = !haveLists || s.listsDirty;
  if (!listDirty_)
    placeChunks();
  edited_ = s.edited;
  previousKinetic_ = ledger_.kinetic;
  kineticGrowthSteps_ = 0;
  deepTracking_ = 0;
  good_.reset();
  return Status::Ok;
}

// --- the step loop -----------------------------------------------------------------------

void World::saveGood() {
  syncPairState();
  if (!good_)
    good_ = std::make_shared<GoodState>();
  good_->p = p_;
  good_->walls = walls_;
  good_->bonds = bonds_;
  good_->list = list_;
  good_->ledger = ledger_;
  good_->step = step_;
  good_->removed = removed_;
  good_->time = time_;
}

void World::restoreGood() {
  if (!good_)
    return;
  p_ = good_->p;
  walls_ = good_->walls;
  bonds_ = good_->bonds;
  list_ = good_->list;
  discardSlices(); // the good state replaces the working copy
  ledger_ = good_->ledger;
  step_ = good_->step;
  removed_ = good_->removed;
  time_ = good_->time;
  listDirty_ = true;
}

Status World::guardFailure(int64_t code, int64_t particle, const DeepContact &contact,
                           uint64_t badStep) {
  std::size_t i = static_cast<std::size_t>(std::max<int64_t>(0, particle));
  ParticleStore bad = p_;
  restoreGood();
  error_ = instabilityMessage(bad, badStep, code, i, params_.dt, contact, stepLimits());
  if (hook_)
    hook_(*this);
  return Status::Instability;
}

Status World::trackDeepContacts(bool triggered) {
  const std::size_t n = p_.size();
  if (triggered)
    deepTracking_ = kDeepTrackingSteps;
  if (deepTracking_ == 0)
    return Status::Ok;
  --deepTracking_;
  // Every contact past R/2: stopped when numerical (judgeDeepContact), else counted. One pass
  // over all contacts, only on tracking steps.
  struct Deep {
    uint32_t i;
    int64_t j; // partner index, or -1 - wall index
    DeepContact c;
    uint64_t smallId;
  };
  std::vector<Deep> deep;
  const double dt = params_.dt;
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t k = list_.pairOffset[i]; k < list_.pairOffset[i + 1]; ++k) {
      uint32_t j = list_.pairJ[k];
      double dx = p_.x[j] - p_.x[i], dy = p_.y[j] - p_.y[i];
      double d = std::sqrt(dx * dx + dy * dy);
      double rMin = std::min(p_.radius[i], p_.radius[j]);
      double u = p_.radius[i] + p_.radius[j] - d;
      if (!(u > kDeepOverlapRatio * rMin))
        continue;
      double vn = d > 0.0 ? ((p_.vx[j] - p_.vx[i]) * dx + (p_.vy[j] - p_.vy[i]) * dy) / d : 0.0;
      deep.push_back({i, j, {u / rMin, -vn * dt / rMin, dt, 0.0},
                      p_.id[p_.radius[i] <= p_.radius[j] ? i : j]});
    }
  const std::vector<WallSegment> &segs = walls_.segments();
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t e = list_.wallOffset[i]; e < list_.wallOffset[i + 1]; ++e) {
      const WallSegment &w = segs[list_.wallIndex[e]];
      double nx, ny;
      double u = wallOverlap(i, w, &nx, &ny);
      if (!(u > kDeepOverlapRatio * p_.radius[i]))
        continue;
      // n points from the wall to the ball: closing is the ball moving against it.
      double vn = (p_.vx[i] - w.vx) * nx + (p_.vy[i] - w.vy) * ny;
      deep.push_back({i, -1 - static_cast<int64_t>(list_.wallIndex[e]),
                      {u / p_.radius[i], -vn * dt / p_.radius[i], dt, 0.0}, p_.id[i]});
    }
  if (deep.empty())
    return Status::Ok;
  std::vector<stability::StiffnessSum> sum = stiffnessSums();
  for (Deep &k : deep) {
    double limit = guaranteedStep(k.i, sum[k.i]);
    if (k.j >= 0)
      limit = std::min(limit, guaranteedStep(static_cast<std::size_t>(k.j), sum[k.j]));
    k.c.localLimit = limit;
    DeepVerdict verdict = judgeDeepContact(k.c);
    if (verdict == DeepVerdict::CentresCrossing)
      return guardFailure(kGuardOverlapCrossing, k.i, k.c, step_ + 1);
    if (verdict == DeepVerdict::StepTooLarge)
      return guardFailure(kGuardOverlapStep, k.i, k.c, step_ + 1);
    if (verdict == DeepVerdict::Physical && k.c.closingRatio > kFastClosingRatio)
      deepTracking_ = kDeepTrackingSteps;
  }
  for (const Deep &k : deep) {
    uint64_t other = k.j >= 0 ? p_.id[k.j] : DeepOverlapLog::kWallKey - static_cast<uint64_t>(-1 - k.j);
    deepLog_.observeDepth(k.c.overlapRatio, step_, k.smallId);
    if (deepLog_.recordPhysical(p_.id[k.i], other, dt / k.c.localLimit) && warningHook_)
      warningHook_(deepOverlapWarning(step_, k.smallId, k.c));
  }
  return Status::Ok;
}

// Wall crossings (issue 6): the one-sided wall pushes only from its left, so a wall that
// drives a particle's centre past its line in one step loses it silently. After the step, a
// wall candidate whose centre is behind the line within the segment (rare: no sqrt, no cost
// otherwise) is a crossing if at the step's start (x - v DT, the wall's nodes - v_w DT) it
// touched the wall from its active side (wallOverlap's test there). Each integration task
// tests its chunk's entries against the walls where the step leaves them (movedWalls_), while
// the chunk is in its core's cache; the poster adds the chunks' counts in chunk order.
World::ChunkCrossings World::wallCrossingsIn(uint64_t begin, uint64_t end) const {
  const double dt = params_.dt;
  ChunkCrossings found;
  // The entries in list order (ascending particle, then wall), so the first crossing
  // reported is the same as in a walk over the particles' rows.
  for (uint32_t e = list_.wallOffset[begin]; e < list_.wallOffset[end]; ++e) {
    const uint32_t i = list_.wallI[e];
    const WallSegment &w = movedWalls_[list_.wallIndex[e]];
    double rx = p_.x[i] - w.x1, ry = p_.y[i] - w.y1;
    if (!(-rx * w.ey + ry * w.ex < 0.0))
      continue;
    double along = rx * w.ex + ry * w.ey;
    if (along < 0.0 || along > w.len)
      continue;
    WallSegment before = w;
    before.x1 -= w.vx * dt;
    before.y1 -= w.vy * dt;
    double nx, ny;
    if (!(segmentOverlap(p_.x[i] - p_.vx[i] * dt, p_.y[i] - p_.vy[i] * dt, p_.radius[i], before,
                         &nx, &ny) > 0.0))
      continue; // behind already, or not touching: not this step's crossing
    if (found.count++ == 0)
      found.first = e;
  }
  return found;
}

void World::countWallCrossings() {
  for (const ChunkCrossings &c : chunkCrossings_) {
    if (c.count == 0)
      continue;
    if (wallCrossings_ == 0 && warningHook_)
      warningHook_(wallCrossingWarning(step_, p_.id[list_.wallI[c.first]],
                                       walls_.ids()[list_.wallIndex[c.first]], params_.dt));
    wallCrossings_ += c.count;
  }
}

void World::measureFuseBounds() {
  speed2_ = largestSpeed2(p_.vx.data(), p_.vy.data(), 0, p_.size());
  minRadius_ = smallestRadius();
}

// A fused step integrates chunk c once the forces of chunks 0..c are done, before the later
// chunks' contacts are seen; the deep-contact check judges the state before any particle moves,
// so it must have nothing to do. It runs while tracking and when the force kernel flags
// VBOX_GUARD_OVERLAP, which needs a contact closing by more than kFastClosingRatio of its
// smaller radius within the step (runawayOverlap). A pair closes by at most
// (|v_i| + |v_j|) dt, a wall contact by (|v_p| + |v_w|) dt; the factor 1 + 1e-6 covers the
// kernel's rounding of the normal and the closing (a few ulps). Particles removed since the
// bounds were measured only lower the speed and raise the radius.
bool World::fusedStepSafe(double dt) const {
  if (!plan_.fuseSteps || deepTracking_ > 0)
    return false;
  const double v = std::sqrt(speed2_);
  double wall = 0.0;
  for (const WallSegment &w : walls_.segments())
    wall = std::max(wall, std::sqrt(w.vx * w.vx + w.vy * w.vy));
  const double closing = std::max(2.0 * v, v + wall) * dt;
  return closing * (1.0 + 1e-6) <= kFastClosingRatio * minRadius_;
}

Status World::stepOnce(const KernelConfig &cfg, vbox_chunk_kernel forces,
                       vbox_chunk_kernel integrate) {
  if (edited_)
    measureFuseBounds();
  if (listDirty_)
    rebuildLists();
  const std::size_t n = p_.size();
  assert(chunkBegin_.back() == n && "the chunks are placed with every list build");
  const uint64_t nChunks = chunkBegin_.size() - 1;
  // A chunk's slots are those of the granule it starts at (cfg.chunkSize is the granule); the
  // others stay +0.0 and VBOX_GUARD_OK (placeChunks), which leave every fold and scan below as
  // it is.
  const uint64_t granule = chunkGranule(), nSlots = (n + granule - 1) / granule;
  assert(chunkLedger_.size() == nSlots * VBOX_LEDGER_SLOTS && chunkSpeed2_.size() == nChunks);

  KernelView v{};
  v.n = n;
  v.x = p_.x.data();
  v.y = p_.y.data();
  v.vx = p_.vx.data();
  v.vy = p_.vy.data();
  v.spin = p_.spin.data();
  v.fx = p_.fx.data();
  v.fy = p_.fy.data();
  v.moment = p_.moment.data();
  v.radius = p_.radius.data();
  v.mass = p_.mass.data();
  v.inertia = p_.inertia.data();
  v.fric = p_.fric.data();
  v.damp = p_.damp.data();
  v.kn = p_.kn.data();
  v.ks = p_.ks.data();
  v.shear = p_.shear.data();
  v.poiss = p_.poiss.data();
  v.model = p_.model.data();
  v.fixFlags = p_.fixFlags.data();
  v.x0 = list_.x0.data();
  v.y0 = list_.y0.data();
  v.pairOffset = list_.pairOffset.data();
  v.pairJ = list_.pairJ.data();
  v.pairFs = list_.pairFs.data();
  v.pairBond = list_.pairBond.data();
  v.pairB = list_.pairB.data();
  v.inOffset = list_.inOffset.data();
  v.inPair = list_.inPair.data();
  v.bonds = bonds_.hot.data();
  v.nBonds = bonds_.size();
  v.bondParams = bonds_.params.data();
  v.bondParamsByBond = bonds_.paramsByBond;
  v.bondParamCount = static_cast<uint32_t>(bonds_.params.size());
  v.walls = walls_.segments().data();
  v.nWalls = static_cast<uint32_t>(walls_.size());
  v.wallOffset = list_.wallOffset.data();
  v.wallIndex = list_.wallIndex.data();
  v.wallFs = list_.wallFs.data();
  v.wallFx = list_.wallFx.data();
  v.wallFy = list_.wallFy.data();
  v.wallM = list_.wallM.data();
  v.chunkLedger = chunkLedger_.data();
  v.chunkStatus = chunkStatus_.data();
  v.pairI = list_.pairI.data();
  v.inByCount = list_.inByCount.data();
  v.inCountStart = list_.inCountStart.data();
  v.inPairByCount = list_.inPairByCount.data();
  v.wallI = list_.wallI.data();
  v.worldFeatures = cfg.features;
  if (plan_.slicePairs && slicedPassCovers(cfg)) {
    if (!slicesBuilt_) {
      slices_.build(list_, chunkBegin_, granule, plan_.threads);
      slicesBuilt_ = true;
      slotsStale_ = true;
    }
    if (slotsStale_) {
      slices_.load(list_, bonds_, plan_.threads);
      slotsStale_ = false;
    }
    // The pair state by slot (vbox_kernel.h): the force kernel's working copy, and the
    // incoming gather's entries as slots.
    v.pairFs = slices_.slotFs.data();
    v.pairB = slices_.slotB.data();
    v.inPair = slices_.inSlot.data();
    v.inPairByCount = slices_.inSlotByCount.data();
    v.granuleSlice = slices_.granuleSlice.data();
    v.sliceStart = slices_.sliceStart.data();
    v.sliceRows = slices_.sliceRows.data();
    v.sliceRowLen = slices_.sliceRowLen.data();
    v.sliceRealRows = slices_.sliceRealRows.data();
    v.slotJ = slices_.slotJ.data();
    v.slotBondIntact = slices_.slotBondIntact.data();
    v.slotBondFn = slices_.slotBondFn.data();
    v.slotBondFs = slices_.slotBondFs.data();
    v.slotBondM = slices_.slotBondM.data();
    v.slotBondParams = slices_.slotBondParams.data();
    slotsAhead_ = true;
  } else {
    syncPairState(); // the CSR pass works on the list's own arrays
    slotsStale_ = true;
  }

  // The members read the config and the view at every task: rewritten every step (or, for
  // the config, next to the caller's locals), their lines would move to this thread's core
  // and back to the others' at their next task (a line crossing the vCPUs costs about 230 ns
  // on the Zen host; docs/performance.md "Per-step lines kept where they are written").
  if (std::memcmp(&config_, &cfg, sizeof cfg) != 0)
    config_ = cfg;
  if (std::memcmp(&view_, &v, sizeof v) != 0)
    view_ = v;
  // Each chunk clears its own ledger and status slots, where its kernels then add and flag:
  // this thread clearing all of them would take every other member's lines each step.
  auto forcesOf = [&](uint64_t c) {
    const uint64_t slot = chunkBegin_[c] / granule;
    std::fill_n(chunkLedger_.begin() + slot * VBOX_LEDGER_SLOTS, VBOX_LEDGER_SLOTS, 0.0);
    chunkStatus_[2 * slot] = VBOX_GUARD_OK;
    chunkStatus_[2 * slot + 1] = 0;
    forces(&config_, &view_, chunkBegin_[c], chunkBegin_[c + 1]);
  };
  movedWalls_.clear();
  for (const WallSegment &w : walls_.segments())
    movedWalls_.push_back(Walls::advanced(w, params_.dt));
  auto integrateOf = [&](uint64_t c) {
    integrate(&config_, &view_, chunkBegin_[c], chunkBegin_[c + 1]);
    chunkSpeed2_[c] = largestSpeed2(view_.vx, view_.vy, chunkBegin_[c], chunkBegin_[c + 1]);
    chunkCrossings_[c] = wallCrossingsIn(chunkBegin_[c], chunkBegin_[c + 1]);
  };
  // Body B's forces on chunk c's particles come from rows i < j, and a row reads only its
  // partners j > i: once chunks 0..c have their forces, chunk c may move, and no later
  // chunk's forces read it. So both orders give the same state. Of the chunks below c only
  // those from chunkNeeds_[c] on have rows reaching into c (their partners are the only
  // particles of c a lower chunk's forces read, and their rows the only body-B entries of c),
  // so chunk c waits for those.
  if (fusedStepSafe(cfg.dt)) {
    parallelForChained(nChunks, plan_.threads, forcesOf, integrateOf,
                       chunkNeeds_.empty() ? nullptr : chunkNeeds_.data());
    ++fusedSteps_;
#ifndef NDEBUG
    for (uint64_t c = 0; c < nSlots; ++c)
      assert(chunkStatus_[2 * c] != VBOX_GUARD_OVERLAP && "fusedStepSafe admitted a flagged step");
#endif
  } else {
    parallelFor(nChunks, plan_.threads, forcesOf);
    // The force phase's overlap trigger: the deep contacts are judged on the state it saw
    // (x^n, v^{n-1/2}), and the status is cleared so the integration can flag a non-finite
    // value.
    bool deepTriggered = false;
    for (uint64_t c = 0; c < nSlots; ++c)
      if (chunkStatus_[2 * c] == VBOX_GUARD_OVERLAP) {
        deepTriggered = true;
        chunkStatus_[2 * c] = VBOX_GUARD_OK;
      }
    if (Status s = trackDeepContacts(deepTriggered); s != Status::Ok)
      return s;
    parallelFor(nChunks, plan_.threads, integrateOf);
  }
  speed2_ = 0.0;
  for (double s2 : chunkSpeed2_)
    speed2_ = s2 > speed2_ || std::isnan(s2) ? s2 : speed2_;
  walls_.advance(params_.dt);
  ++step_;
  time_ += params_.dt;
  countWallCrossings();

  for (uint64_t c = 0; c < nSlots; ++c)
    if (chunkStatus_[2 * c] != VBOX_GUARD_OK)
      return guardFailure(chunkStatus_[2 * c], chunkStatus_[2 * c + 1], DeepContact{}, step_);

  ledger_.addStep(chunkLedger_.data(), nSlots, edited_);
  edited_ = false;
  // Energy created from nothing: a large positive residual while kinetic energy keeps growing.
  if (ledger_.residual() > 0.5 * ledger_.scale() && ledger_.scale() > 0.0 &&
      ledger_.kinetic > previousKinetic_) {
    if (++kineticGrowthSteps_ >= kKineticGrowthSteps) {
      std::size_t fastest = 0;
      double vmax = -1.0;
      for (std::size_t i = 0; i < n; ++i) {
        double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i];
        if (v2 > vmax) {
          vmax = v2;
          fastest = i;
        }
      }
      kineticGrowthSteps_ = 0;
      return guardFailure(kGuardKineticGrowth, static_cast<int64_t>(fastest), DeepContact{}, step_);
    }
  } else {
    kineticGrowthSteps_ = 0;
  }
  previousKinetic_ = ledger_.kinetic;

  double maxDisp2 = 0.0;
  for (uint64_t c = 0; c < nSlots; ++c)
    maxDisp2 = std::max(maxDisp2, chunkLedger_[c * VBOX_LEDGER_SLOTS + VBOX_LEDGER_MAX_DISP2]);
  double disp = std::sqrt(maxDisp2);
  if (2.0 * disp > skin_ || disp + walls_.maxDisplacementSinceBuild() > skin_)
    listDirty_ = true;
  if (step_ % kGoodStateEvery == 0)
    saveGood();
  return Status::Ok;
}

Status World::runUntil(uint64_t maxSteps, const std::function<bool()> &done) {
  if (Status s = validateForCycle(); s != Status::Ok)
    return s;
  KernelConfig cfg = kernelConfig();
  const bool specialised = specialisedForces_ && specialisedIntegrate_ &&
                           (cfg.features & ~specialisedFeatures_) == 0;
  vbox_chunk_kernel forces = specialised ? specialisedForces_ : vbox_kernel_contact_forces;
  vbox_chunk_kernel integrate = specialised ? specialisedIntegrate_ : vbox_kernel_integrate;
  measureFuseBounds();
  saveGood();
  // One thread team for the whole run: a step's four loop hand-offs cost a short poll
  // instead of a thread wake-up each (docs/performance.md "Thread team"). A scene of one
  // chunk has no parallel step loop to serve.
  Status status = Status::Ok;
  parallelSession(p_.size() > plan_.chunkSize ? plan_.threads : 1, [&] {
    for (uint64_t k = 0; k < maxSteps && !done(); ++k) {
      if (params_.frac > 0.0 && (listDirty_ || k == 0)) {
        double crit = criticalTimeStep();
        if (!(crit < INFINITY)) {
          status = fail(Status::InvalidInput, "SET FRAC: no stiffness to estimate a time step from");
          return;
        }
        params_.dt = cfg.dt = std::min(params_.frac * crit, movingWallTimeStep());
      }
      if (status = stepOnce(cfg, forces, integrate); status != Status::Ok)
        return;
      if (observer_ && observer_())
        return;
    }
  });
  return status;
}

Status World::cycle(uint64_t steps) {
  return runUntil(steps, [] { return false; });
}

Status World::runUntilWallMoved(int32_t id, double distance, uint64_t maxSteps) {
  int32_t w = walls_.find(id);
  if (w < 0)
    return fail(Status::InvalidInput, "no wall with ID " + std::to_string(id));
  if (!finite(distance) || distance < 0.0)
    return fail(Status::InvalidInput, "the wall distance must be finite and >= 0");
  const WallSegment &s = walls_.segment(w);
  if (distance > 0.0 && s.vx == 0.0 && s.vy == 0.0)
    return fail(Status::InvalidInput, "wall " + std::to_string(id) + " does not move; set its XV/YV first");
  double start = walls_.travelled(w);
  return runUntil(maxSteps == 0 ? UINT64_MAX : maxSteps,
                  [&] { return walls_.travelled(w) - start >= distance * (1.0 - 1e-12); });
}

} // namespace vbox
