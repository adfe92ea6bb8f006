// MaterialTablePass: which material values the particles of each run phase can hold
// (ARCHITECTURE.md §1). A parameter with one value across all particles becomes a kernel
// constant; otherwise it stays a per-particle array.
//
// The pass follows populations (the particles of one BALL/GEN/GLINE/LOAD op, or of a
// restored checkpoint) and, per population and parameter, the set of values its members may
// hold. A PROP covers a population fully when it has no RANGE or its RANGE is exactly the
// GROUP every member of the population is in; it misses it when that GROUP is a different
// one; any other RANGE covers it partly (the value joins the set). So the manual's
// `GEN ... GROUP sed` followed by `PROP ... RANGE GROUP sed` stays uniform.
#include "ir/Passes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vbox::ir {
namespace {

constexpr int kMixedGroup = -2; // members are in different or unknown groups

/// The values one parameter may take over a population.
struct ValueSet {
  std::vector<double> values; // distinct
  bool unset = false;         // some members never had it set
  bool unknown = false;       // decided at run time (restored checkpoint)

  static ValueSet none() { return {{}, true, false}; }
  void assign(double v) { *this = {{v}, false, false}; }
  void add(double v) {
    if (std::find(values.begin(), values.end(), v) == values.end())
      values.push_back(v);
  }
  void merge(const ValueSet &o) {
    for (double v : o.values)
      add(v);
    unset |= o.unset;
    unknown |= o.unknown;
  }
};

struct Population {
  int group = kNoGroup;
  double minRadius = 0;                  // 0: known only at run time
  std::optional<double> yLow, yHigh;     // extent of the centres when created, m
  std::array<ValueSet, kMaterialParamCount> params;
  bool parallelBond = false, contactBond = false;
  ValueSet ebmod, gbmod;

  Population() { params.fill(ValueSet::none()); }
  ValueSet &operator[](MaterialParam p) { return params[static_cast<std::size_t>(p)]; }
  const ValueSet &operator[](MaterialParam p) const { return params[static_cast<std::size_t>(p)]; }
};

enum class Coverage { None, Partial, Full };

Coverage coverage(const Selector &selector, const Population &population) {
  if (selector.all())
    return Coverage::Full;
  const int group = selector.onlyGroup();
  if (group == kNoGroup || population.group == kMixedGroup)
    return Coverage::Partial;
  return group == population.group ? Coverage::Full : Coverage::None;
}

void apply(ValueSet &set, Coverage c, double value) {
  if (c == Coverage::Full)
    set.assign(value);
  else if (c == Coverage::Partial)
    set.add(value);
}

class MaterialTablePass final : public ScenePass {
public:
  const char *name() const override { return "material-table"; }

  void run(Scene &scene, std::vector<Issue> &) override {
    scene.phases.clear();
    populations_.clear();
    for (std::size_t i = 0; i < scene.ops.size(); ++i) {
      const Op &op = scene.ops[i];
      std::visit([&](const auto &o) { step(o); }, op.payload);
      if (isRun(op))
        scene.phases.push_back(phaseAt(i));
    }
  }

private:
  void step(const StartSceneOp &) { populations_.clear(); }
  void step(const RestoreOp &) {
    populations_.clear();
    Population restored;
    restored.group = kMixedGroup;
    for (ValueSet &set : restored.params)
      set.unknown = true;
    restored.parallelBond = restored.contactBond = true;
    restored.ebmod.unknown = restored.gbmod.unknown = true;
    populations_.push_back(restored);
  }
  void step(const LoadOp &) {
    Population loaded;
    loaded.group = kMixedGroup; // the file's fourth column may name groups
    populations_.push_back(loaded);
  }
  void step(const CreateBallOp &o) { created(o.group, o.radius, o.y, o.y); }
  void step(const GenerateOp &o) {
    created(o.group, *std::min_element(o.radii.begin(), o.radii.end()), o.y.lo.literal(),
            o.y.hi.literal());
  }
  void step(const GenerateLineOp &o) {
    Population &line =
        created(o.group, o.radius, std::min(o.y1, o.y2), std::max(o.y1, o.y2));
    if (o.kn)
      line[MaterialParam::Kn].assign(*o.kn);
    if (o.ks)
      line[MaterialParam::Ks].assign(*o.ks);
    if (o.fric)
      line[MaterialParam::Fric].assign(*o.fric);
  }
  void step(const SetPropertiesOp &o) {
    for (Population &p : populations_) {
      const Coverage c = coverage(o.selector, p);
      auto set = [&](MaterialParam param, const std::optional<double> &value) {
        if (value)
          apply(p[param], c, *value);
      };
      set(MaterialParam::Density, o.density);
      set(MaterialParam::Fric, o.fric);
      set(MaterialParam::Damp, o.damp);
      set(MaterialParam::Kn, o.kn);
      set(MaterialParam::Ks, o.ks);
      set(MaterialParam::Shear, o.shear);
      set(MaterialParam::Poiss, o.poiss);
      if (o.model)
        apply(p[MaterialParam::Model], c, *o.model == ContactModel::Hertz ? 1.0 : 0.0);
      if (o.group && c != Coverage::None && p.group != *o.group)
        p.group = c == Coverage::Full ? *o.group : kMixedGroup;
    }
  }
  void step(const CreateBondsOp &o) {
    for (Population &p : populations_) {
      const Coverage c = coverage(o.selector, p);
      if (c == Coverage::None)
        continue;
      if (o.kind == CreateBondsOp::Kind::Parallel) {
        p.parallelBond = true;
        p.ebmod.add(o.ebmod);
        p.gbmod.add(o.gbmod);
      } else {
        p.contactBond = true;
      }
    }
  }
  void step(const BreakBondsOp &o) {
    for (Population &p : populations_)
      if (coverage(o.selector, p) == Coverage::Full)
        p.parallelBond = p.contactBond = false;
  }
  void step(const DeleteOp &o) {
    std::erase_if(populations_,
                  [&](const Population &p) { return coverage(o.selector, p) == Coverage::Full; });
    // Erosion from above (`DEL RANGE y <level> <far above>`) lowers the pile top.
    if (o.selector.terms.size() != 1 || o.selector.terms[0].kind != SelectorTerm::Kind::Box ||
        o.selector.terms[0].x || !o.selector.terms[0].y)
      return;
    auto lo = o.selector.terms[0].y->lo.literal(), hi = o.selector.terms[0].y->hi.literal();
    for (Population &p : populations_)
      if (lo && hi && p.yHigh && *hi >= *p.yHigh && *lo < *p.yHigh)
        p.yHigh = std::max(*lo, p.yLow.value_or(*lo));
  }
  template <class T> void step(const T &) {}

  Population &created(int group, double minRadius, std::optional<double> yLow,
                      std::optional<double> yHigh) {
    Population p;
    p.group = group;
    p.minRadius = minRadius;
    p.yLow = yLow;
    p.yHigh = yHigh;
    populations_.push_back(p);
    return populations_.back();
  }

  Phase phaseAt(std::size_t opIndex) const {
    Phase phase;
    phase.op = opIndex;
    for (std::size_t k = 0; k < kMaterialParamCount; ++k) {
      ValueSet all = ValueSet::none();
      all.unset = false;
      bool any = false;
      for (const Population &p : populations_) {
        all.merge(p.params[k]);
        any = true;
      }
      ParamState &state = phase.materials.params[k];
      if (!any || (all.values.empty() && !all.unknown))
        state.kind = ParamState::Unset;
      else if (all.values.size() == 1 && !all.unset && !all.unknown)
        state = {ParamState::Uniform, all.values[0]};
      else
        state.kind = ParamState::Varying;
    }
    std::optional<double> low, high;
    for (const Population &p : populations_) {
      addKinds(p, phase.kinds);
      if (p.yLow && p.yHigh) {
        low = std::min(low.value_or(*p.yLow), *p.yLow);
        high = std::max(high.value_or(*p.yHigh), *p.yHigh);
      }
    }
    // An over-estimate after erosion (DEL), which only makes the estimate more careful.
    phase.pileHeight = low && high ? *high - *low : 0.0;
    return phase;
  }

  /// Every combination of the population's possible values, deduplicated into `kinds`.
  static void addKinds(const Population &p, std::vector<MaterialKind> &kinds) {
    MaterialKind base;
    base.parallelBond = p.parallelBond;
    base.contactBond = p.contactBond;
    base.minRadius = p.minRadius;
    base.known = p.minRadius > 0;
    for (const ValueSet &set : p.params)
      base.known = base.known && !set.unknown;
    if (!base.known) {
      pushUnique(kinds, base);
      return;
    }
    // Unset values count as 0 (and the linear model), what a particle never PROPped holds.
    auto options = [](const ValueSet &set) {
      std::vector<double> values = set.values;
      if (set.unset || values.empty())
        values.push_back(0.0);
      return values;
    };
    std::vector<MaterialKind> partial{base};
    auto expand = [&](const ValueSet &set, auto assign) {
      std::vector<MaterialKind> next;
      for (const MaterialKind &kind : partial)
        for (double v : options(set)) {
          MaterialKind k = kind;
          assign(k, v);
          next.push_back(k);
        }
      partial = std::move(next);
    };
    expand(p[MaterialParam::Model], [](MaterialKind &k, double v) {
      k.model = v != 0 ? ContactModel::Hertz : ContactModel::Linear;
    });
    expand(p[MaterialParam::Density], [](MaterialKind &k, double v) { k.density = v; });
    expand(p[MaterialParam::Kn], [](MaterialKind &k, double v) { k.kn = v; });
    expand(p[MaterialParam::Ks], [](MaterialKind &k, double v) { k.ks = v; });
    expand(p[MaterialParam::Shear], [](MaterialKind &k, double v) { k.shear = v; });
    expand(p[MaterialParam::Poiss], [](MaterialKind &k, double v) { k.poiss = v; });
    expand(p[MaterialParam::Fric], [](MaterialKind &k, double v) { k.fric = v; });
    if (p.parallelBond) {
      expand(p.ebmod, [](MaterialKind &k, double v) { k.ebmod = v; });
      expand(p.gbmod, [](MaterialKind &k, double v) { k.gbmod = v; });
    }
    for (const MaterialKind &kind : partial)
      pushUnique(kinds, kind);
  }

  static void pushUnique(std::vector<MaterialKind> &kinds, const MaterialKind &kind) {
    for (MaterialKind &existing : kinds) {
      const bool same = existing.known == kind.known && existing.model == kind.model &&
                        existing.density == kind.density && existing.kn == kind.kn &&
                        existing.ks == kind.ks && existing.shear == kind.shear &&
                        existing.poiss == kind.poiss && existing.fric == kind.fric &&
                        existing.parallelBond == kind.parallelBond &&
                        existing.contactBond == kind.contactBond &&
                        existing.ebmod == kind.ebmod && existing.gbmod == kind.gbmod;
      if (same) {
        existing.minRadius = std::min(existing.minRadius, kind.minRadius);
        return;
      }
    }
    kinds.push_back(kind);
  }

  std::vector<Population> populations_;
};

} // namespace

std::unique_ptr<ScenePass> createMaterialTablePass() { return std::make_unique<MaterialTablePass>(); }

} // namespace vbox::ir
