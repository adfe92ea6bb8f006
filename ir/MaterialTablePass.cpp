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
  std::array<ValueSet, kMaterialParamCount> params;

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
  void step(const RestoreOp &o) {
    populations_.clear();
    Population restored;
    restored.group = kMixedGroup;
    for (std::size_t k = 0; k < kMaterialParamCount; ++k) {
      ValueSet &set = restored.params[k];
      // Read at compile time: the values the checkpoint's particles hold; else run-time data.
      set.unset = false;
      set.unknown = !o.state;
      if (o.state)
        for (double v : o.state->values[k])
          set.add(v);
    }
    if (!o.state || o.state->particles > 0)
      populations_.push_back(restored);
  }
  void step(const LoadOp &) {
    Population loaded;
    loaded.group = kMixedGroup; // the file's fourth column may name groups
    populations_.push_back(loaded);
  }
  void step(const CreateBallOp &o) { created(o.group); }
  void step(const GenerateOp &o) { created(o.group); }
  void step(const GenerateLineOp &o) {
    Population &line = created(o.group);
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
  void step(const DeleteOp &o) {
    std::erase_if(populations_,
                  [&](const Population &p) { return coverage(o.selector, p) == Coverage::Full; });
  }
  template <class T> void step(const T &) {}

  Population &created(int group) {
    Population p;
    p.group = group;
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
      if (!any || (all.values.empty() && !all.unknown)) {
        state.kind = ParamState::Unset;
        continue;
      }
      // A member that never had it set holds the engine's default, 0 (linear model).
      if (all.unset) {
        all.add(0.0);
        all.unset = false;
      }
      if (all.values.size() == 1 && !all.unknown)
        state = {ParamState::Uniform, all.values[0]};
      else
        state.kind = ParamState::Varying;
    }
    return phase;
  }

  std::vector<Population> populations_;
};

} // namespace

std::unique_ptr<ScenePass> createMaterialTablePass() { return std::make_unique<MaterialTablePass>(); }

} // namespace vbox::ir
