// Critical time step of a known starting pack (PHYSICS.md §9); see PackTimeStep.h.
#include "stability/PackTimeStep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <utility>

namespace vbox::stability {

namespace {

/// A particle's springs, with how many and the largest overlap for the reason text.
struct ParticleSprings {
  StiffnessSum sum;
  int contacts = 0; // touching particles and walls
  int bonds = 0;    // intact bonds
  double maxOverlap = 0.0; // m
};

void add(ParticleSprings& s, double kn, double ks, double lever, double kBend, double overlap,
         bool bonded) {
  addContactStiffness(s.sum, kn, ks, lever, kBend);
  s.contacts += overlap > 0.0;
  s.bonds += bonded;
  s.maxOverlap = std::max(s.maxOverlap, overlap);
}

/// Normal and shear springs of one contact at overlap (or, bonded, separation) u > 0.
std::pair<double, double> contactSprings(const HertzContact* hertz, double kn, double ks, double u,
                                         bool shearSticks) {
  if (hertz) {
    double normal = hertzTangentNormalStiffness(*hertz, u);
    double shear = shearSticks ? hertzShearStiffness(*hertz, hertz->hn * u * std::sqrt(u)) : 0.0;
    return {normal, shear};
  }
  return {kn, shearSticks ? ks : 0.0};
}

/// Overlap of particle p with a wall segment: R − distance to the segment.
double wallOverlap(const PackParticle& p, const PackWall& w) {
  double ex = w.x2 - w.x1, ey = w.y2 - w.y1;
  double len2 = ex * ex + ey * ey;
  double rx = p.x - w.x1, ry = p.y - w.y1;
  double t = len2 > 0.0 ? std::clamp((rx * ex + ry * ey) / len2, 0.0, 1.0) : 0.0;
  double dx = rx - t * ex, dy = ry - t * ey;
  return p.radius - std::sqrt(dx * dx + dy * dy);
}

std::pair<std::size_t, std::size_t> orderedPair(std::size_t i, std::size_t j) {
  return i < j ? std::pair{i, j} : std::pair{j, i};
}

} // namespace

ContactSprings ballBallSprings(const PackParticle& a, const PackParticle& b, double u,
                               const PackBond* bond) {
  ContactSprings k;
  bool contactBond = bond && bond->kind == BondKind::Contact;
  if (u > 0.0 || contactBond) {
    bool sticks = std::min(a.fric, b.fric) > 0.0 || contactBond;
    if (a.model == ContactModel::Hertz && b.model == ContactModel::Hertz) {
      HertzContact c = hertzBallBall(a.radius, a.shear, a.poiss, b.radius, b.shear, b.poiss);
      std::tie(k.kn, k.ks) = contactSprings(&c, 0.0, 0.0, std::fabs(u), sticks);
    } else {
      std::tie(k.kn, k.ks) = contactSprings(nullptr, seriesStiffness(a.kn, b.kn),
                                            seriesStiffness(a.ks, b.ks), std::fabs(u), sticks);
    }
  }
  if (bond && bond->kind == BondKind::Elastic) {
    k.kn += bond->knA;
    k.ks += bond->ksA;
    k.bend = bond->knI;
  }
  return k;
}

ContactSprings ballWallSprings(const PackParticle& p, const PackWall& w, double u,
                               HertzWallMode mode) {
  bool sticks = std::min(p.fric, w.fric) > 0.0;
  ContactSprings k;
  if (p.model == ContactModel::Hertz) {
    HertzContact c = hertzBallWall(p.radius, p.shear, p.poiss, mode);
    std::tie(k.kn, k.ks) = contactSprings(&c, 0.0, 0.0, u, sticks);
  } else {
    std::tie(k.kn, k.ks) = contactSprings(nullptr, seriesStiffness(p.kn, w.kn),
                                          seriesStiffness(p.ks, w.ks), u, sticks);
  }
  return k;
}

PackEstimate estimatePack(const PackInput& pack) {
  PackEstimate result;
  const std::vector<PackParticle>& ps = pack.particles;
  const std::size_t n = ps.size();
  std::vector<double> x(n), y(n), r(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = ps[i].x, y[i] = ps[i].y, r[i] = ps[i].radius;
  std::vector<ParticleSprings> springs(n);

  // Bonds by pair, so a bonded contact is counted once with its bond.
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::size_t>> bondOf;
  for (std::size_t k = 0; k < pack.bonds.size(); ++k) {
    const PackBond& b = pack.bonds[k];
    if (b.a < n && b.b < n && b.a != b.b)
      bondOf.push_back({orderedPair(b.a, b.b), k});
  }
  std::sort(bondOf.begin(), bondOf.end());
  std::vector<bool> bondCounted(pack.bonds.size(), false);

  auto addPair = [&](std::size_t i, std::size_t j, double u, const PackBond* bond) {
    ContactSprings k = ballBallSprings(ps[i], ps[j], u, bond);
    double overlap = std::max(0.0, u);
    add(springs[i], k.kn, k.ks, ps[i].radius - 0.5 * u, k.bend, overlap, bond != nullptr);
    add(springs[j], k.kn, k.ks, ps[j].radius - 0.5 * u, k.bend, overlap, bond != nullptr);
  };
  auto findBond = [&](std::size_t i, std::size_t j) -> std::size_t {
    auto key = std::make_pair(orderedPair(i, j), std::size_t{0});
    auto it = std::lower_bound(bondOf.begin(), bondOf.end(), key);
    return it != bondOf.end() && it->first == key.first ? it->second : pack.bonds.size();
  };

  for (const TouchingPair& t : touchingPairs(x.data(), y.data(), r.data(), n)) {
    std::size_t k = findBond(t.i, t.j);
    const PackBond* bond = k < pack.bonds.size() ? &pack.bonds[k] : nullptr;
    if (bond)
      bondCounted[k] = true;
    addPair(t.i, t.j, t.overlap, bond);
    ++result.pairContacts;
  }
  // Bonds whose particles do not touch: the bond's springs (a contact bond holds the
  // contact springs at the separation).
  for (const auto& [pair, k] : bondOf) {
    if (bondCounted[k])
      continue;
    bondCounted[k] = true;
    double dx = x[pair.second] - x[pair.first], dy = y[pair.second] - y[pair.first];
    double u = r[pair.first] + r[pair.second] - std::sqrt(dx * dx + dy * dy);
    addPair(pair.first, pair.second, u, &pack.bonds[k]);
  }

  for (std::size_t i = 0; i < n; ++i)
    for (const PackWall& w : pack.walls) {
      const PackParticle& p = ps[i];
      double u = wallOverlap(p, w);
      if (u <= 0.0)
        continue;
      ContactSprings k = ballWallSprings(p, w, u, pack.hertzWall);
      add(springs[i], k.kn, k.ks, p.radius - 0.5 * u, 0.0, u, false);
      ++result.wallContacts;
    }

  double bestDamped = PackEstimate::kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const PackParticle& p = ps[i];
    if (!(p.mass > 0.0) || !(p.inertia > 0.0))
      continue;
    const StiffnessSum& sum = springs[i].sum;
    double step = particleCriticalStep(p.mass, p.inertia, sum);
    double damping = localDampingFactor(p.damp);
    if (!(step * damping < bestDamped))
      continue;
    bestDamped = step * damping;
    result.pfcStep = step;
    result.dampingFactor = damping;
    result.particle = i;
    double tran = sum.kTran > 0.0 ? std::sqrt(p.mass / sum.kTran) : PackEstimate::kInf;
    result.limit = tran <= step ? StepLimit::Translation : StepLimit::Rotation;
    result.contacts = springs[i].contacts;
    result.bonds = springs[i].bonds;
    result.maxOverlapRatio = springs[i].maxOverlap / p.radius;
    result.kTran = sum.kTran;
    result.kRot = sum.kRot;
  }
  if (bestDamped < PackEstimate::kInf) {
    result.critical = kPackFactor * bestDamped;
    result.safeStep = kGuaranteedFactor * bestDamped;
  }
  return result;
}

SceneEstimate withPack(const SceneEstimate& prior, const PackEstimate& pack,
                       const PackInput& input, MassConvention mass) {
  if (!(pack.critical < prior.critical))
    return prior;
  SceneEstimate e = prior;
  e.critical = pack.critical;
  e.safeStep = pack.safeStep;
  e.safeFraction = kGuaranteedFactor / kPackFactor;
  e.pfcStep = pack.pfcStep;
  e.dampingFactor = pack.dampingFactor;
  e.limit = pack.limit;
  e.kTran = pack.kTran;
  e.kRot = pack.kRot;
  e.loadFactor = 0.0;
  e.contactForce = 0.0;
  const PackParticle& p = input.particles[pack.particle];
  char text[320];
  std::snprintf(text, sizeof text, "a %g m %s %s of the starting pack at (%g, %g) m", p.radius,
                p.model == ContactModel::Hertz ? "Hertz" : "linear",
                mass == MassConvention::Disk ? "disk" : "sphere", p.x, p.y);
  e.label = text;
  std::snprintf(text, sizeof text, "its %d contact%s (overlap up to %.3g R)", pack.contacts,
                pack.contacts == 1 ? "" : "s", pack.maxOverlapRatio);
  std::string springs = text;
  if (pack.bonds > 0)
    springs += " and " + std::to_string(pack.bonds) + (pack.bonds == 1 ? " bond" : " bonds");
  if (pack.limit == StepLimit::Translation)
    std::snprintf(text, sizeof text, " have k_n+k_s %.3g N/m in all", pack.kTran);
  else
    std::snprintf(text, sizeof text,
                  " have rotational stiffness %.3g N*m/rad in all (rotation limits)", pack.kRot);
  e.reason = e.label + ": " + springs + text;
  if (p.damp > 0.0)
    e.reason += "; " + dampingReason(p.damp, pack.dampingFactor);
  return e;
}

} // namespace vbox::stability
