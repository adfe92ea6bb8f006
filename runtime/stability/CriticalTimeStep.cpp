// Critical time step estimates (PHYSICS.md §1.3, §4, §5, §9); see CriticalTimeStep.h.
#include "stability/CriticalTimeStep.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace vbox::stability {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

/// Fraction of the estimated limit recommended for DT. The estimate is a lower bound for
/// linear springs (Gershgorin), but Hertz stiffness rises under transient overlaps and real
/// packs carry force chains above the mean, so keep a margin.
constexpr double kSafeFraction = 0.8;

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

void addContactStiffness(StiffnessSum& sum, double kn, double ks, double lever, double kBend) {
  sum.kTran += kn + ks;
  sum.kRot += ks * lever * lever + kBend;
}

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
    double overlap = std::pow(5.0 * mass * v * v / (4.0 * c.hn), 0.4);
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

SceneEstimate estimateScene(const SceneInput& scene) {
  SceneEstimate best;
  best.critical = kInf;
  best.pfcStep = kInf;
  best.safeFraction = kSafeFraction;
  best.safeStep = kInf;
  const double z = std::max(1, scene.coordination);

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
      bool sticks = std::min(self.fric, other.fric) > 0.0 || (self.contactBond && other.contactBond);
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
    if (!(step < best.pfcStep))
      continue;
    best.pfcStep = step;
    best.kind = i;
    best.limit = tran <= rot ? StepLimit::Translation : StepLimit::Rotation;
    best.contactForce = stiffest.force;
    double weight = mp.mass * scene.load.gravity;
    best.loadFactor = weight > 0.0 ? stiffest.force / weight : 0.0;
    best.kTran = sum.kTran;
    best.kRot = sum.kRot;
  }

  if (best.pfcStep == kInf) {
    best.reason = "no contact can carry force, so no stiffness limits the time step";
    return best;
  }
  best.critical = kNetworkFactor * best.pfcStep;
  best.safeStep = kSafeFraction * best.critical;

  const MaterialKind& k = scene.kinds[best.kind];
  char text[320];
  if (best.limit == StepLimit::Translation)
    std::snprintf(text, sizeof text,
                  "%d contacts of k_n+k_s %.3g N/m at %.3g N each (%.3gx the particle weight)",
                  scene.coordination, best.kTran / z, best.contactForce, best.loadFactor);
  else
    std::snprintf(text, sizeof text,
                  "rotation: %d contacts of shear and bending stiffness %.3g N*m/rad each",
                  scene.coordination, best.kRot / z);
  best.reason = describeKind(scene, k) + ": " + text;
  return best;
}

Verdict classifyTimeStep(double dt, const SceneEstimate& estimate) {
  if (dt > estimate.critical)
    return Verdict::Refused;
  if (dt > estimate.safeStep)
    return Verdict::Warned;
  return Verdict::Stable;
}

} // namespace vbox::stability
