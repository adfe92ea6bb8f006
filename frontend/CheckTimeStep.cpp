//===- CheckTimeStep.cpp - materials per population and the time step (§5, §9) -===//
// What PROP sets is tracked per particle population (one GEN, BALL, GLINE, LOAD
// or RES) as the range of values it may hold. A RANGE that may reach only some
// of a population's particles splits it into the part it reaches (given the
// values for certain) and the rest, since which particles those are only the
// run can tell. At each CYC and IMPLE the populations must have a complete
// material, and the scene's critical time step (vbox::stability, PHYSICS.md §9)
// bounds DT: above the limit is an error, above the safe fraction a warning.
// Within a population extremes are combined (lightest density, stiffest
// modulus), so the estimate errs on the safe side; particles whose places are
// known (LOAD, RES) add the estimate of their real contacts (estimatePack).
#include "CheckerImpl.h"

#include "Spelling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace vbox {

const char *missingMaterial(const Population &pop) {
  if (pop.density.maybeUnset) return "DENSITY";
  if (pop.modelMaybeUnset) return "contact model (HERTZ with SHEAR and POISS, or KN and KS)";
  if (pop.maybeHertz && pop.shear.maybeUnset) return "SHEAR (the HERTZ model needs it)";
  if (pop.maybeHertz && pop.poiss.maybeUnset) return "POISS (the HERTZ model needs it)";
  if (pop.maybeLinear && pop.kn.maybeUnset) return "KN (the linear model needs it)";
  return nullptr;
}

namespace {
void apply(PossibleValue &v, const std::optional<Num> &n, bool certain) {
  if (n) v.assign(n->value, certain);
}

/// A byte key of everything that distinguishes two populations (doubles as raw bytes:
/// exact, and cheap enough to build on every PROP of a long script). Once a population's
/// material is complete its groups no longer matter for what a run needs (a later PROP can
/// only widen its values), so complete populations with the same material share a key and
/// are merged, their groups joined: this keeps the checker linear in the script's size.
std::string signature(const Population &p) {
  bool complete = missingMaterial(p) == nullptr;
  std::string s(1, complete ? 'c' : 'i');
  auto put = [&s](const void *data, size_t n) { s.append(static_cast<const char *>(data), n); };
  size_t n = p.radii.size();
  put(&n, sizeof n);
  put(p.radii.data(), n * sizeof(double));
  // A split part's groups tell it from its other part (kept apart, or the split is lost).
  if (!complete || p.splitPart) {
    for (const std::string &g : p.groups) {
      s += g;
      s += '\0';
    }
    s += p.anyGroup ? '\2' : '\1';
  }
  for (const PossibleValue *v :
       {&p.density, &p.shear, &p.poiss, &p.kn, &p.ks, &p.fric, &p.ebmod, &p.gbmod, &p.damp}) {
    put(&v->lo, sizeof v->lo);
    put(&v->hi, sizeof v->hi);
    s += char(v->maybeUnset);
  }
  s.push_back(char(p.maybeHertz | p.maybeLinear << 1 | p.modelMaybeUnset << 2 | p.maybeContactBond << 3 |
                   p.reportedMissing << 4 | p.splitPart << 5));
  return s;
}

auto kindKey(const stability::MaterialKind &k) {
  return std::tuple(int(k.model), k.density, k.kn, k.ks, k.shear, k.poiss, k.radius, k.fric, k.damp,
                    k.bondEbmod, k.bondGbmod, k.contactBond);
}

bool sameScene(const stability::SceneInput &a, const stability::SceneInput &b) {
  auto wallKey = [](const stability::WallKind &w) { return std::tuple(w.kn, w.ks, w.fric); };
  if (a.kinds.size() != b.kinds.size() || a.walls.size() != b.walls.size() || a.mass != b.mass ||
      a.hertzWall != b.hertzWall || a.coordination != b.coordination)
    return false;
  for (size_t i = 0; i < a.kinds.size(); ++i)
    if (kindKey(a.kinds[i]) != kindKey(b.kinds[i])) return false;
  for (size_t i = 0; i < a.walls.size(); ++i)
    if (wallKey(a.walls[i]) != wallKey(b.walls[i])) return false;
  const stability::SceneLoad &la = a.load, &lb = b.load;
  return std::tuple(la.gravity, la.pileHeight, la.packing, la.impactSpeed, la.overlapRatio) ==
         std::tuple(lb.gravity, lb.pileHeight, lb.packing, lb.impactSpeed, lb.overlapRatio);
}
/// Two significant digits, rounded down: a DT the user can type that is below the bound.
std::string roundDown(double v) {
  if (!(v > 0) || !std::isfinite(v)) return formatNumber(v);
  double scale = std::pow(10.0, std::floor(std::log10(v)) - 1);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", std::floor(v / scale + 1e-9) * scale);
  return buf;
}
} // namespace

void Checker::joinPopulation(size_t into, size_t from) {
  Population &a = populations_[into], &b = populations_[from];
  a.yLow = std::min(a.yLow, b.yLow);
  a.yHigh = std::max(a.yHigh, b.yHigh);
  a.anyGroup = a.anyGroup || b.anyGroup;
  if (!a.anyGroup) {
    for (const std::string &g : b.groups)
      if (a.groups.insert(g).second) populationsByGroup_[g].push_back(into);
    if (a.groups.size() > Population::kMaxTrackedGroups) a.anyGroup = true;
  }
  if (a.anyGroup && !a.groups.empty()) {
    a.groups.clear();
    anyGroupPopulations_.push_back(into);
  }
  b.merged = true;
  b.mergedInto = into;
  b.groups.clear();
}

size_t Checker::livePopulation(size_t i) const {
  while (populations_[i].merged) i = populations_[i].mergedInto;
  return i;
}

std::vector<size_t> Checker::familyMembers(size_t family) const {
  // Its own populations, the ones they merged into, and the parts later split from any of
  // those (a part always comes after the population it was split from).
  std::vector<bool> holds(populations_.size(), false);
  std::vector<size_t> members;
  for (size_t i = family; i < populations_.size(); ++i) {
    const Population &pop = populations_[i];
    if (pop.family != family && !(pop.splitFrom && holds[*pop.splitFrom])) continue;
    holds[i] = true;
    size_t live = livePopulation(i);
    holds[live] = true;
    members.push_back(live);
  }
  std::sort(members.begin(), members.end());
  members.erase(std::unique(members.begin(), members.end()), members.end());
  return members;
}

Population Checker::familyValues(size_t family) const {
  std::vector<size_t> members = familyMembers(family);
  Population all = populations_[members.front()];
  for (size_t k = 1; k < members.size(); ++k) {
    const Population &m = populations_[members[k]];
    for (PossibleValue Population::*v : {&Population::density, &Population::shear, &Population::poiss,
                                         &Population::kn, &Population::ks, &Population::fric, &Population::ebmod,
                                         &Population::gbmod, &Population::damp}) {
      (all.*v).lo = std::min((all.*v).lo, (m.*v).lo);
      (all.*v).hi = std::max((all.*v).hi, (m.*v).hi);
    }
    all.maybeHertz |= m.maybeHertz;
    all.maybeLinear |= m.maybeLinear;
  }
  return all;
}

stability::PackInput Checker::packInput(bool preferHertz) const {
  stability::PackInput in;
  in.hertzWall = hertzWallMode_;
  auto convention = diskMasses_ ? stability::MassConvention::Disk : stability::MassConvention::Sphere;
  for (const StartingPack &pack : startingPacks_) {
    const Population pop = familyValues(pack.population);
    const Population &was = pack.restoredValues;
    // The checkpoint's value while the population still holds what was restored, else the
    // conservative extreme of what it may hold now.
    auto value = [&](const std::vector<double> &file, PossibleValue Population::*v, bool lowest, size_t i) {
      const PossibleValue &now = pop.*v, &then = was.*v;
      if (pack.restored && now.lo == then.lo && now.hi == then.hi) return file[i];
      if (!now.everSet()) return 0.0;
      return lowest ? now.lo : now.hi;
    };
    bool modelKept = pack.restored && pop.maybeHertz == was.maybeHertz && pop.maybeLinear == was.maybeLinear;
    size_t first = in.particles.size();
    for (size_t i = 0; i < pack.r.size(); ++i) {
      stability::PackParticle p;
      p.x = pack.x[i], p.y = pack.y[i], p.radius = pack.r[i];
      bool hertz = modelKept ? bool(pack.hertz[i]) : pop.maybeHertz && (preferHertz || !pop.maybeLinear);
      p.model = hertz ? stability::ContactModel::Hertz : stability::ContactModel::Linear;
      double density = value(pack.density, &Population::density, true, i);
      stability::MassProperties mp = stability::particleMass(p.radius, density, convention);
      p.mass = mp.mass, p.inertia = mp.inertia;
      p.kn = value(pack.kn, &Population::kn, false, i);
      p.ks = value(pack.ks, &Population::ks, false, i);
      p.shear = value(pack.shear, &Population::shear, false, i);
      p.poiss = value(pack.poiss, &Population::poiss, false, i);
      p.fric = value(pack.fric, &Population::fric, false, i);
      p.damp = std::max(0.0, value(pack.damp, &Population::damp, false, i));
      in.particles.push_back(p);
    }
    for (stability::PackBond b : pack.bonds) {
      b.a += first, b.b += first;
      in.bonds.push_back(b);
    }
  }
  for (const auto &[id, w] : walls_) in.walls.insert(in.walls.end(), w.segments.begin(), w.segments.end());
  return in;
}

void Checker::estimateStartingPacks() {
  std::string key(1, char(diskMasses_));
  key.append(reinterpret_cast<const char *>(&wallsVersion_), sizeof wallsVersion_);
  for (const StartingPack &pack : startingPacks_)
    for (size_t i : familyMembers(pack.population)) key += signature(populations_[i]);
  if (key == packKey_) return;
  packKey_ = std::move(key);
  packInput_ = packInput(true);
  packEstimate_ = stability::estimatePack(packInput_);
  bool eitherModel = false;
  for (const StartingPack &pack : startingPacks_) {
    Population pop = familyValues(pack.population);
    eitherModel |= pop.maybeHertz && pop.maybeLinear;
  }
  if (!eitherModel) return;
  stability::PackInput linear = packInput(false);
  stability::PackEstimate e = stability::estimatePack(linear);
  if (e.critical < packEstimate_.critical) packInput_ = std::move(linear), packEstimate_ = e;
}

/// Drops merged and repeated entries from a list of population indices, in place.
const std::vector<size_t> &Checker::compactLive(std::vector<size_t> &list) const {
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
  list.erase(std::remove_if(list.begin(), list.end(), [this](size_t i) { return populations_[i].merged; }),
             list.end());
  return list;
}

/// Files population i under its signature, joining it into a live one with the same.
void Checker::indexPopulation(size_t i) {
  auto [it, inserted] = populationIndex_.try_emplace(signature(populations_[i]), i);
  if (!inserted && it->second != i) joinPopulation(it->second, i);
}

void Checker::addPopulation(Population p) {
  pileTop_ = std::max(pileTop_, p.yHigh);
  pileBottom_ = std::min(pileBottom_, p.yLow);
  size_t i = populations_.size();
  for (const std::string &g : p.groups) populationsByGroup_[g].push_back(i);
  if (p.anyGroup) anyGroupPopulations_.push_back(i);
  p.family = i;
  populations_.push_back(std::move(p));
  livePopulations_.push_back(i);
  indexPopulation(i);
  populationsChanged_ = true;
}

/// Gives `pop` (population index i) what PROP `p` sets, certainly or possibly.
void Checker::assignMaterial(Population &pop, size_t i, const PropCmd &p, bool certain) {
  apply(pop.density, p.density, certain);
  apply(pop.shear, p.shear, certain);
  apply(pop.poiss, p.poiss, certain);
  apply(pop.kn, p.kn, certain);
  apply(pop.ks, p.ks, certain);
  apply(pop.fric, p.fric, certain);
  apply(pop.ebmod, p.ebmod, certain);
  apply(pop.gbmod, p.gbmod, certain);
  apply(pop.damp, p.damp, certain);
  bool linear = !p.hertz && (p.kn || p.ks);
  if (p.hertz || linear) {
    if (certain) {
      pop.maybeHertz = bool(p.hertz);
      pop.maybeLinear = linear;
      pop.modelMaybeUnset = false;
    } else {
      pop.maybeHertz |= bool(p.hertz);
      pop.maybeLinear |= linear;
    }
  }
  if (p.setsContactBond()) pop.maybeContactBond = true;
  if (!p.group) return;
  std::string group = toLower(p.group->text);
  if (certain) {
    pop.groups = {group};
    pop.anyGroup = false;
    populationsByGroup_[group].push_back(i);
  } else if (!pop.anyGroup && pop.groups.insert(group).second) {
    populationsByGroup_[group].push_back(i);
    if (pop.groups.size() > Population::kMaxTrackedGroups) {
      pop.groups.clear();
      pop.anyGroup = true;
      anyGroupPopulations_.push_back(i);
    }
  }
}

/// The live populations a RANGE may reach: a RANGE of one GROUP term only those filed
/// under that group (and those that may carry any group).
std::vector<size_t> Checker::rangeCandidates(const std::optional<RangeExpr> &sel) {
  std::vector<size_t> candidates;
  if (sel && sel->terms.size() == 1 && sel->terms[0].kind == RangeTerm::Group) {
    auto it = populationsByGroup_.find(toLower(sel->terms[0].group.text));
    if (it != populationsByGroup_.end()) candidates = compactLive(it->second);
    const std::vector<size_t> &any = compactLive(anyGroupPopulations_);
    candidates.insert(candidates.end(), any.begin(), any.end());
  } else {
    candidates = compactLive(livePopulations_);
  }
  return candidates;
}

void Checker::applyMaterial(const PropCmd &p) {
  bool material = p.density || p.shear || p.poiss || p.kn || p.ks || p.fric || p.ebmod || p.gbmod || p.damp ||
                  p.hertz || p.setsContactBond() || p.group;
  if (!material) return; // colour, velocity: nothing the checker follows
  const auto &sel = p.selection;
  std::vector<size_t> touched;
  std::vector<Population> parts; // the reached parts of populations a RANGE splits
  for (size_t i : rangeCandidates(sel)) {
    Population &pop = populations_[i];
    if (pop.merged) continue;
    bool may = false, certain = false;
    rangeReach(pop, sel, may, certain);
    if (!may) continue;
    auto old = populationIndex_.find(signature(pop));
    if (old != populationIndex_.end() && old->second == i) populationIndex_.erase(old);
    touched.push_back(i);
    if (!certain && splitParts_ < kMaxSplitParts) {
      // The RANGE may reach some of its particles: those it reaches get the values for
      // certain, the others keep theirs. Which particles, and whether either part is empty,
      // only the run can tell; both parts stay, each with the values it really holds.
      ++splitParts_;
      pop.splitPart = true;
      Population part = pop;
      part.splitFrom = i;
      size_t index = populations_.size() + parts.size();
      for (const std::string &g : part.groups) populationsByGroup_[g].push_back(index);
      assignMaterial(part, index, p, true);
      parts.push_back(std::move(part));
      continue;
    }
    assignMaterial(pop, i, p, certain);
  }
  for (size_t i : touched)
    if (!populations_[i].merged) indexPopulation(i);
  for (Population &part : parts) {
    size_t i = populations_.size();
    if (part.anyGroup) anyGroupPopulations_.push_back(i);
    populations_.push_back(std::move(part));
    livePopulations_.push_back(i);
    indexPopulation(i);
  }
  if (!touched.empty()) populationsChanged_ = true;
}

void Checker::checkRunPhase(const Command &run) {
  RunPhaseFacts phase;
  phase.command = &run;
  phase.dt = frac_ ? std::nullopt : dt_;
  phase.frac = frac_;
  phase.diskMasses = diskMasses_;
  if ((facts_.restoredState && !restoredParticles_) || populations_.empty()) {
    facts_.phases.push_back(phase);
    return;
  }
  // Nothing about the particles changed since the last run: same verdict, not repeated.
  if (!populationsChanged_ && lastPhase_ && lastPhase_->dt == phase.dt && lastPhase_->frac == phase.frac &&
      lastPhase_->diskMasses == phase.diskMasses && wallsVersion_ == lastWallsVersion_ &&
      gravity_ == lastGravity_ && fastestSpeed_ == lastSpeed_) {
    phase.estimate = lastPhase_->estimate;
    phase.verdict = lastPhase_->verdict;
    phase.wallSpeeds = lastPhase_->wallSpeeds;
    facts_.phases.push_back(phase);
    return;
  }
  populationsChanged_ = false;
  bool complete = true;
  for (size_t i : compactLive(livePopulations_)) {
    Population &pop = populations_[i];
    if (pop.merged) continue;
    const char *missing = missingMaterial(pop);
    if (!missing) continue;
    complete = false;
    if (pop.reportedMissing) continue;
    auto stale = populationIndex_.find(signature(pop));
    if (stale != populationIndex_.end() && stale->second == i) populationIndex_.erase(stale);
    pop.reportedMissing = true;
    indexPopulation(i);
    // Parts a RANGE split from one population share its command: one error for them.
    if (!missingReported_.insert({pop.origin, missing}).second) continue;
    diags_.report(pop.origin->nameRange.begin, diag::err_material_missing) << missing << pop.origin->nameRange;
    diags_.report(run.nameRange.begin, diag::note_run_starts_here) << run.nameRange;
  }
  if (!complete) {
    populationsChanged_ = true; // report the next population at the next run
    facts_.phases.push_back(phase);
    return;
  }

  stability::SceneInput scene;
  for (size_t i : compactLive(livePopulations_))
    for (double r : populations_[i].radii) {
      const Population &pop = populations_[i];
      auto add = [&](stability::ContactModel model) {
        stability::MaterialKind k;
        k.model = model;
        k.density = pop.density.lo;
        k.kn = pop.kn.everSet() ? pop.kn.hi : 0.0;
        k.ks = pop.ks.everSet() ? pop.ks.hi : 0.0;
        k.shear = pop.shear.everSet() ? pop.shear.hi : 0.0;
        k.poiss = pop.poiss.everSet() ? pop.poiss.hi : 0.0;
        k.radius = r;
        k.fric = pop.fric.everSet() ? pop.fric.hi : 0.0;
        // Local damping lowers the limit (stability::localDampingFactor): the largest DAMP
        // the particles may hold; unset is the engine's 0.
        k.damp = pop.damp.everSet() ? std::max(0.0, pop.damp.hi) : 0.0;
        k.bondEbmod = pop.ebmod.everSet() ? pop.ebmod.hi : 0.0;
        k.bondGbmod = pop.gbmod.everSet() ? pop.gbmod.hi : 0.0;
        k.contactBond = pop.maybeContactBond;
        scene.kinds.push_back(k);
      };
      if (pop.maybeHertz) add(stability::ContactModel::Hertz);
      if (pop.maybeLinear) add(stability::ContactModel::Linear);
    }
  // Populations that differ only in their groups are one kind of material.
  std::sort(scene.kinds.begin(), scene.kinds.end(),
            [](const auto &a, const auto &b) { return kindKey(a) < kindKey(b); });
  scene.kinds.erase(std::unique(scene.kinds.begin(), scene.kinds.end(),
                                [](const auto &a, const auto &b) { return kindKey(a) == kindKey(b); }),
                    scene.kinds.end());
  for (const auto &[id, w] : walls_)
    if (w.created || w.restored) scene.walls.push_back({w.kn, w.ks, w.fric});
  scene.mass = diskMasses_ ? stability::MassConvention::Disk : stability::MassConvention::Sphere;
  scene.load.gravity = gravity_;
  scene.load.pileHeight = std::max(0.0, pileTop_ - pileBottom_);
  scene.load.impactSpeed = fastestSpeed_;
  // Most runs of a long script repeat the scene of the run before.
  if (!lastScene_ || !sameScene(*lastScene_, scene)) {
    lastEstimate_ = stability::estimateScene(scene);
    lastScene_ = std::move(scene);
  }
  // Particles whose places are known: their real contacts, with the a-priori estimate for
  // what the pack does not show (impacts from moving walls, contacts still to form).
  stability::SceneEstimate estimate = lastEstimate_;
  if (!startingPacks_.empty()) {
    estimateStartingPacks();
    estimate = stability::withPack(lastEstimate_, packEstimate_, packInput_, lastScene_->mass);
  }
  phase.estimate = estimate;
  if (phase.dt) {
    stability::Verdict verdict = stability::classifyTimeStep(*phase.dt, estimate);
    phase.verdict = verdict;
    std::pair<double, double> key{*phase.dt, estimate.critical};
    if (verdict != stability::Verdict::Stable && lastReportedStep_ != key) {
      lastReportedStep_ = key;
      bool refused = verdict == stability::Verdict::Refused;
      double bound = refused ? estimate.critical : estimate.safeStep;
      diags_.report(dtRange_.begin, refused ? diag::err_time_step_unstable : diag::warn_time_step_large)
          << *phase.dt << roundDown(bound) << dtRange_;
      diags_.report(dtRange_.begin, diag::note_time_step_reason) << estimate.reason << roundDown(estimate.safeStep);
      diags_.report(run.nameRange.begin, diag::note_run_starts_here) << run.nameRange;
    }
  }
  checkWallSpeeds(run, phase.dt, phase);
  lastPhase_ = phase;
  lastWallsVersion_ = wallsVersion_;
  lastGravity_ = gravity_;
  lastSpeed_ = fastestSpeed_;
  facts_.phases.push_back(phase);
}

/// A moving wall: its advance per step against the smallest radius (classifyWallSpeed, at a
/// fixed DT, recorded in every phase) and how deep it drives into a resting particle
/// (classifyWallImpact, any DT, SET FRAC too); each wall is reported once for a given speed,
/// DT and radius.
void Checker::checkWallSpeeds(const Command &run, std::optional<double> dt, RunPhaseFacts &phase) {
  double minRadius = std::numeric_limits<double>::infinity();
  for (size_t i : compactLive(livePopulations_))
    for (double r : populations_[i].radii) minRadius = std::min(minRadius, r);
  if (!std::isfinite(minRadius) || !lastScene_) return;
  for (auto &[id, w] : walls_) {
    double speed = std::hypot(w.xv, w.yv);
    if (!w.velocityKnown || !w.velocitySetBy || speed == 0) continue;
    stability::Verdict advance = dt ? stability::classifyWallSpeed(speed, *dt, minRadius) : stability::Verdict::Stable;
    if (dt) phase.wallSpeeds.push_back({id, speed * *dt, minRadius, advance});
    auto key = std::tuple(speed, dt.value_or(0.0), minRadius);
    if (w.reportedSpeed == key) continue;
    stability::WallImpact impact = stability::wallImpact(*lastScene_, {w.kn, w.ks, w.fric}, speed);
    stability::Verdict depth = stability::classifyWallImpact(impact);
    if (advance == stability::Verdict::Stable && depth == stability::Verdict::Stable) continue;
    w.reportedSpeed = key;
    if (advance != stability::Verdict::Stable) {
      bool refused = advance == stability::Verdict::Refused;
      diags_.report(run.nameRange.begin, refused ? diag::err_wall_too_fast : diag::warn_wall_fast)
          << id << speed * *dt << *dt << minRadius << run.nameRange;
      diags_.report(w.velocitySetBy->nameRange.begin, diag::note_wall_velocity_here) << id << w.velocitySetBy->range;
    }
    if (depth != stability::Verdict::Stable) {
      bool refused = depth == stability::Verdict::Refused;
      diags_.report(run.nameRange.begin, refused ? diag::err_wall_impact_through : diag::warn_wall_impact_deep)
          << id << speed << std::round(impact.overlapRatio * 100.0) / 100.0 << impact.radius << run.nameRange;
      diags_.report(w.velocitySetBy->nameRange.begin, diag::note_wall_impact_speed) << id << w.velocitySetBy->range;
    }
  }
}

} // namespace vbox
