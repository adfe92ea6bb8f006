// Critical time step estimates (PHYSICS.md §1.3, §4, §5, §9); see CriticalTimeStep.h.
#include "stability/CriticalTimeStep.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>

namespace vbox::stability {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

double mindlinCoefficient(const HertzContact& c) {
  return 2.0 * std::cbrt(3.0 * c.shear * c.shear * (1.0 - c.poiss) * c.rTilde) /
         (2.0 - c.poiss);
}
} // namespace

MassProperties particleMass(double radius, double density, MassConvention convention) {
  if (convention == MassConvention::Disk) {
    double m = density * kPi * radius * radius;
    return {m, 0.5 * m * radius * radius};
  }
  double m = density * 4.0 / 3.0 * kPi * radius * radius * radius;
  return {m, 0.4 * m * radius * radius};
}

double rayleighTimeStep(double radius, double density, double shearModulus, double poisson) {
  assert(shearModulus > 0.0);
  return kPi * radius * std::sqrt(density / shearModulus) / (0.1631 * poisson + 0.8766);
}

double seriesStiffness(double kA, double kB) {
  if (kA <= 0.0 || kB <= 0.0)
    return 0.0;
  return kA * kB / (kA + kB);
}

double hertzNormalCoefficient(double rTilde, double shear, double poiss) {
  return 2.0 * shear * std::sqrt(2.0 * rTilde) / (3.0 * (1.0 - poiss));
}

HertzContact hertzBallBall(double radiusA, double shearA, double poissA, double radiusB,
                           double shearB, double poissB) {
  HertzContact c;
  c.rTilde = 2.0 * radiusA * radiusB / (radiusA + radiusB);
  c.shear = 0.5 * (shearA + shearB);
  c.poiss = 0.5 * (poissA + poissB);
  c.hn = hertzNormalCoefficient(c.rTilde, c.shear, c.poiss);
  return c;
}

HertzContact hertzBallWall(double radius, double shear, double poiss, HertzWallMode mode) {
  HertzContact c{0.0, mode == HertzWallMode::C ? 2.0 * radius : radius, shear, poiss};
  c.hn = hertzNormalCoefficient(c.rTilde, shear, poiss);
  if (mode == HertzWallMode::B)
    c.hn *= 2.0 * std::sqrt(2.0); // the law sees U = 2δ: hn(2δ)^{3/2} = 2√2·hn·δ^{3/2}
  return c;
}

double hertzOverlapAtForce(const HertzContact& c, double normalForce) {
  if (normalForce <= 0.0)
    return 0.0;
  return std::pow(normalForce / c.hn, 2.0 / 3.0);
}

double hertzTangentNormalStiffness(const HertzContact& c, double overlap) {
  if (overlap <= 0.0)
    return 0.0;
  return 1.5 * c.hn * std::sqrt(overlap);
}

double hertzShearStiffness(const HertzContact& c, double normalForce) {
  return mindlinCoefficient(c) * std::cbrt(std::fabs(normalForce));
}

double hertzImpactOverlap(const HertzContact& c, double mass, double speed) {
  return std::pow(5.0 * mass * speed * speed / (4.0 * c.hn), 0.4);
}

void addContactStiffness(StiffnessSum& sum, double kn, double ks, double lever, double kBend) {
  sum.kTran += kn + ks;
  sum.kRot += ks * lever * lever + kBend;
}

double localDampingFactor(double alpha) { return 1.0 / std::sqrt(1.0 + std::max(0.0, alpha)); }

double particleCriticalStep(double mass, double inertia, const StiffnessSum& sum) {
  double tran = sum.kTran > 0.0 ? std::sqrt(mass / sum.kTran) : kInf;
  double rot = sum.kRot > 0.0 ? std::sqrt(inertia / sum.kRot) : kInf;
  return std::min(tran, rot);
}

double pileContactForce(const SceneInput& scene, std::size_t kind) {
  assert(kind < scene.kinds.size());
  const SceneLoad& load = scene.load;
  double arealMass = 0.0; // kg per m² of the 2D section, heaviest material
  for (const MaterialKind& k : scene.kinds)
    arealMass = std::max(arealMass, particleMass(k.radius, k.density, scene.mass).mass /
                                        (kPi * k.radius * k.radius));
  const MaterialKind& self = scene.kinds[kind];
  double ownWeight = particleMass(self.radius, self.density, scene.mass).mass * load.gravity;
  double stress = load.packing * load.gravity * load.pileHeight * arealMass;
  double z = std::max(1, scene.coordination);
  return 2.0 * kPi * self.radius * stress / (z * load.packing) + ownWeight;
}

namespace {

/// Stiffness one contact of `self` adds against one partner, at the scene's load.
struct PartnerStiffness {
  double kn = 0.0, ks = 0.0, kBend = 0.0, force = 0.0;
};

/// Normal force a Hertz contact carries: the pile load, an impact at the scene's fastest
/// approach speed (Johnson: δ_max = (5mv²/(4hn))^{2/5}, with the particle's full mass as the
/// conservative m*), or the stated initial overlap, whichever is largest.
double hertzDesignForce(const SceneInput& scene, const MaterialKind& self, double mass,
                        const HertzContact& c, double pileForce) {
  double force = pileForce;
  double v = scene.load.impactSpeed;
  if (v > 0.0) {
    double overlap = hertzImpactOverlap(c, mass, v);
    force = std::max(force, c.hn * overlap * std::sqrt(overlap));
  }
  if (scene.load.overlapRatio > 0.0) {
    double overlap = scene.load.overlapRatio * self.radius;
    force = std::max(force, c.hn * overlap * std::sqrt(overlap));
  }
  return force;
}

PartnerStiffness hertzPartner(const SceneInput& scene, const MaterialKind& self, double mass,
                              const HertzContact& c, double pileForce, bool shearSticks) {
  PartnerStiffness p;
  p.force = hertzDesignForce(scene, self, mass, c, pileForce);
  p.kn = hertzTangentNormalStiffness(c, hertzOverlapAtForce(c, p.force));
  p.ks = shearSticks ? hertzShearStiffness(c, p.force) : 0.0;
  return p;
}

/// Elastic bond springs between two bonded balls (PHYSICS §8.1–8.2): slab section for
/// disc masses, circular for spheres; bond radius = the smaller ball radius.
void addBond(PartnerStiffness& p, const MaterialKind& a, const MaterialKind& b,
             MassConvention mass) {
  if (a.bondEbmod <= 0.0 || b.bondEbmod <= 0.0)
    return;
  double r = std::min(a.radius, b.radius);
  bool slab = mass == MassConvention::Disk;
  double area = slab ? 2.0 * r : kPi * r * r;
  double inertia = slab ? 2.0 * r * r * r / 3.0 : 0.25 * area * r * r;
  double sumR = a.radius + b.radius;
  double knBar = std::max(a.bondEbmod, b.bondEbmod) / sumR;
  double ksBar = std::max(a.bondGbmod, b.bondGbmod) / sumR;
  p.kn += knBar * area;
  p.ks += ksBar * area;
  p.kBend = knBar * inertia;
}

std::string describeKind(const SceneInput& scene, const MaterialKind& k) {
  const char* model = k.model == ContactModel::Hertz ? "Hertz" : "linear";
  const char* shape = scene.mass == MassConvention::Disk ? "disks" : "spheres";
  char text[160];
  if (scene.mass == MassConvention::Disk && k.model == ContactModel::Hertz)
    std::snprintf(text, sizeof text, "%g m %s %s (disc masses are %.3gx lighter than spheres)",
                  k.radius, model, shape, 4.0 * k.radius / 3.0);
  else
    std::snprintf(text, sizeof text, "%g m %s %s", k.radius, model, shape);
  return text;
}

} // namespace

std::string formatSeconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", t);
  return text;
}

std::string dampingReason(double damp, double factor) {
  return "DAMP " + formatSeconds(damp) + " lowers the limit by " + formatSeconds(factor);
}

SceneEstimate estimateScene(const SceneInput& scene) {
  SceneEstimate best;
  best.critical = kInf;
  best.safeStep = kInf;
  best.pfcStep = kInf;
  best.safeFraction = kGuaranteedFactor / kPackFactor;
  const double z = std::max(1, scene.coordination);
  double bestDamped = kInf;

  for (std::size_t i = 0; i < scene.kinds.size(); ++i) {
    const MaterialKind& self = scene.kinds[i];
    if (self.radius <= 0.0 || self.density <= 0.0)
      continue; // the checker reports bad PROP values itself
    MassProperties mp = particleMass(self.radius, self.density, scene.mass);
    double pileForce = pileContactForce(scene, i);
    if (self.model == ContactModel::Hertz && self.shear > 0.0) {
      double tr = rayleighTimeStep(self.radius, self.density, self.shear, self.poiss);
      best.rayleigh = best.rayleigh > 0.0 ? std::min(best.rayleigh, tr) : tr;
    }

    // The stiffest partner sets the sums: every one of the z load-carrying contacts is
    // assumed to be of that kind.
    PartnerStiffness stiffest;
    auto consider = [&](const PartnerStiffness& p) {
      double bend = std::max(stiffest.kBend, p.kBend);
      if (p.kn + p.ks > stiffest.kn + stiffest.ks)
        stiffest = p;
      stiffest.kBend = bend;
    };
    for (const MaterialKind& other : scene.kinds) {
      if (other.model != self.model || other.radius <= 0.0)
        continue; // mixed Hertz/linear pairs are a script error (PHYSICS §5.4)
      bool sticks =
          std::min(self.fric, other.fric) > 0.0 || (self.contactBond && other.contactBond);
      PartnerStiffness p;
      if (self.model == ContactModel::Hertz) {
        if (self.shear <= 0.0 || other.shear <= 0.0)
          continue;
        HertzContact c = hertzBallBall(self.radius, self.shear, self.poiss, other.radius,
                                       other.shear, other.poiss);
        p = hertzPartner(scene, self, mp.mass, c, pileForce, sticks);
      } else {
        p.kn = seriesStiffness(self.kn, other.kn);
        p.ks = sticks ? seriesStiffness(self.ks, other.ks) : 0.0;
        p.force = pileForce;
      }
      addBond(p, self, other, scene.mass);
      consider(p);
    }
    for (const WallKind& w : scene.walls) {
      bool sticks = std::min(self.fric, w.fric) > 0.0;
      PartnerStiffness p;
      if (self.model == ContactModel::Hertz) {
        if (self.shear <= 0.0)
          continue;
        HertzContact c = hertzBallWall(self.radius, self.shear, self.poiss, scene.hertzWall);
        p = hertzPartner(scene, self, mp.mass, c, pileForce, sticks);
      } else {
        p.kn = seriesStiffness(self.kn, w.kn);
        p.ks = sticks ? seriesStiffness(self.ks, w.ks) : 0.0;
        p.force = pileForce;
      }
      consider(p);
    }

    StiffnessSum sum;
    sum.kTran = z * (stiffest.kn + stiffest.ks);
    sum.kRot = z * (stiffest.ks * self.radius * self.radius + stiffest.kBend);
    double tran = sum.kTran > 0.0 ? std::sqrt(mp.mass / sum.kTran) : kInf;
    double rot = sum.kRot > 0.0 ? std::sqrt(mp.inertia / sum.kRot) : kInf;
    double step = std::min(tran, rot);
    double damping = localDampingFactor(self.damp);
    if (!(step * damping < bestDamped))
      continue;
    bestDamped = step * damping;
    best.pfcStep = step;
    best.dampingFactor = damping;
    best.kind = i;
    best.limit = tran <= rot ? StepLimit::Translation : StepLimit::Rotation;
    best.contactForce = stiffest.force;
    double weight = mp.mass * scene.load.gravity;
    best.loadFactor = weight > 0.0 ? stiffest.force / weight : 0.0;
    best.kTran = sum.kTran;
    best.kRot = sum.kRot;
  }

  if (bestDamped == kInf) {
    best.reason = "no contact can carry force, so no stiffness limits the time step";
    return best;
  }
  best.critical = kPackFactor * bestDamped;
  best.safeStep = kGuaranteedFactor * bestDamped;

  const MaterialKind& k = scene.kinds[best.kind];
  best.label = describeKind(scene, k);
  char text[320];
  if (best.limit == StepLimit::Translation && best.loadFactor > 0.0)
    std::snprintf(text, sizeof text,
                  "%d contacts of k_n+k_s %.3g N/m at %.3g N each (%.3gx the particle weight)",
                  scene.coordination, best.kTran / z, best.contactForce, best.loadFactor);
  else if (best.limit == StepLimit::Translation)
    std::snprintf(text, sizeof text, "%d contacts of k_n+k_s %.3g N/m at %.3g N each",
                  scene.coordination, best.kTran / z, best.contactForce);
  else
    std::snprintf(text, sizeof text,
                  "rotation: %d contacts of shear and bending stiffness %.3g N*m/rad each",
                  scene.coordination, best.kRot / z);
  best.reason = best.label + ": " + text;
  if (k.damp > 0.0)
    best.reason += "; " + dampingReason(k.damp, best.dampingFactor);
  return best;
}

std::vector<TouchingPair> touchingPairs(const double* x, const double* y, const double* radius,
                                        std::size_t n) {
  std::vector<TouchingPair> pairs;
  if (n == 0)
    return pairs;
  double rMax = 0.0, xMin = x[0], yMin = y[0];
  for (std::size_t i = 0; i < n; ++i) {
    rMax = std::max(rMax, radius[i]);
    xMin = std::min(xMin, x[i]);
    yMin = std::min(yMin, y[i]);
  }
  if (!(rMax > 0.0))
    return pairs;
  const double cell = 2.0 * rMax;
  auto cellOf = [&](std::size_t i) {
    return std::pair<std::int64_t, std::int64_t>{
        static_cast<std::int64_t>((x[i] - xMin) / cell),
        static_cast<std::int64_t>((y[i] - yMin) / cell)};
  };
  // Particles sorted by cell; each looks at its own and the 8 surrounding cells.
  std::vector<std::pair<std::pair<std::int64_t, std::int64_t>, std::size_t>> sorted(n);
  for (std::size_t i = 0; i < n; ++i)
    sorted[i] = {cellOf(i), i};
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < n; ++i) {
    auto [cx, cy] = cellOf(i);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        std::pair<std::int64_t, std::int64_t> key{cx + dx, cy + dy};
        auto first = std::lower_bound(sorted.begin(), sorted.end(),
                                      std::make_pair(key, std::size_t{0}));
        for (auto it = first; it != sorted.end() && it->first == key; ++it) {
          std::size_t j = it->second;
          if (j <= i)
            continue; // each pair once
          double ddx = x[j] - x[i], ddy = y[j] - y[i];
          double overlap = radius[i] + radius[j] - std::sqrt(ddx * ddx + ddy * ddy);
          if (overlap > 0.0)
            pairs.push_back({i, j, overlap});
        }
      }
  }
  return pairs;
}

PackStatistics packStatistics(const double* x, const double* y, const double* radius,
                              std::size_t n) {
  PackStatistics stats;
  stats.particles = n;
  if (n == 0)
    return stats;
  std::vector<int> coordination(n, 0);
  for (const TouchingPair& p : touchingPairs(x, y, radius, n)) {
    ++stats.contacts;
    ++coordination[p.i];
    ++coordination[p.j];
    stats.maxOverlapRatio =
        std::max(stats.maxOverlapRatio, p.overlap / std::min(radius[p.i], radius[p.j]));
  }
  stats.maxCoordination = *std::max_element(coordination.begin(), coordination.end());
  stats.meanCoordination = 2.0 * static_cast<double>(stats.contacts) / static_cast<double>(n);
  return stats;
}

void applyPackStatistics(SceneInput& scene, const PackStatistics& pack) {
  scene.coordination = std::max(scene.coordination, pack.maxCoordination);
  scene.load.overlapRatio = std::max(scene.load.overlapRatio, pack.maxOverlapRatio);
}

Verdict classifyWallSpeed(double speed, double dt, double minRadius) {
  double travel = std::fabs(speed) * dt;
  if (travel >= minRadius)
    return Verdict::Refused;
  if (travel > kWallTravelWarnFraction * minRadius)
    return Verdict::Warned;
  return Verdict::Stable;
}

WallImpact wallImpact(const SceneInput& scene, const WallKind& wall, double speed) {
  WallImpact deepest;
  if (speed == 0.0)
    return deepest;
  for (const MaterialKind& k : scene.kinds) {
    if (k.radius <= 0.0 || k.density <= 0.0)
      continue;
    double mass = particleMass(k.radius, k.density, scene.mass).mass;
    double overlap = 0.0;
    if (k.model == ContactModel::Hertz && k.shear > 0.0) {
      overlap = hertzImpactOverlap(hertzBallWall(k.radius, k.shear, k.poiss, scene.hertzWall),
                                   mass, std::fabs(speed));
    } else if (k.model == ContactModel::Linear) {
      double kn = seriesStiffness(k.kn, wall.kn);
      if (kn > 0.0)
        overlap = std::fabs(speed) * std::sqrt(mass / kn);
    }
    if (overlap / k.radius > deepest.overlapRatio)
      deepest = {overlap / k.radius, k.radius};
  }
  return deepest;
}

Verdict classifyWallImpact(const WallImpact& impact) {
  if (impact.overlapRatio > kWallImpactRefuseRatio)
    return Verdict::Refused;
  if (impact.overlapRatio > kWallImpactWarnRatio)
    return Verdict::Warned;
  return Verdict::Stable;
}

double wallSpeedTimeStep(double speed, double minRadius) {
  return speed != 0.0 ? kWallTravelWarnFraction * minRadius / std::fabs(speed) : INFINITY;
}

Verdict classifyTimeStep(double dt, const SceneEstimate& estimate) {
  if (dt > estimate.critical)
    return Verdict::Refused;
  if (dt > estimate.safeStep)
    return Verdict::Warned;
  return Verdict::Stable;
}

double roundStepDown(double step) {
  if (!(step > 0.0) || !std::isfinite(step))
    return step;
  double decade = std::pow(10.0, std::floor(std::log10(step)));
  double digit = std::floor(step / decade * (1.0 + 1e-12));
  if (digit < 1.0) // log10 rounded step up into the next decade
    return 9.0 * decade / 10.0;
  return digit * decade;
}

TimeStepAdvice adviseTimeStep(const SceneInput& scene, double dt) {
  TimeStepAdvice advice;
  advice.estimate = estimateScene(scene);
  const SceneEstimate& e = advice.estimate;
  advice.verdict = classifyTimeStep(dt, e);
  advice.suggestedDt = roundStepDown(e.safeStep);
  if (advice.verdict == Verdict::Stable)
    return advice;
  std::string text = "DT " + formatSeconds(dt) + " s ";
  if (advice.verdict == Verdict::Refused)
    text += "exceeds the critical time step " + formatSeconds(e.critical) + " s of " + e.label;
  else
    text += "is above the guaranteed-stable time step " + formatSeconds(e.safeStep) +
            " s of " + e.label + " (critical about " + formatSeconds(e.critical) + " s)";
  text += "; use SET DT " + formatSeconds(advice.suggestedDt);
  if (scene.mass == MassConvention::Disk &&
      scene.kinds[e.kind].model == ContactModel::Hertz) {
    SceneInput spheres = scene;
    spheres.mass = MassConvention::Sphere;
    if (classifyTimeStep(dt, estimateScene(spheres)) == Verdict::Stable)
      text += " or SET disk off";
  }
  advice.message = text;
  return advice;
}

} // namespace vbox::stability
