// FeatureSetPass: which physics and outputs each run phase, and the whole program, may use
// (ARCHITECTURE.md §1), and the time step each phase runs with. Codegen specialises the step
// kernel to a phase's set: a feature that is false leaves no code. Contact models, damping
// and friction come from the material table, so that pass runs first.
#include "ir/Passes.h"

#include <algorithm>
#include <map>

namespace vbox::ir {
namespace {

bool mayBeNonZero(const ParamState &state) {
  return state.kind == ParamState::Varying || (state.kind == ParamState::Uniform && state.value != 0);
}

struct WallState {
  double xv = 0, yv = 0;
  double fric = 0;
};

class FeatureSetPass final : public ScenePass {
public:
  const char *name() const override { return "feature-set"; }

  void run(Scene &scene, std::vector<Issue> &issues) override {
    if (!scene.ops.empty() && std::count_if(scene.ops.begin(), scene.ops.end(), isRun) !=
                                  static_cast<std::ptrdiff_t>(scene.phases.size())) {
      issues.push_back({Issue::Error, {}, "feature-set needs the material-table pass first"});
      return;
    }
    std::size_t phase = 0;
    FeatureSet program;
    for (std::size_t i = 0; i < scene.ops.size(); ++i) {
      const Op &op = scene.ops[i];
      std::visit([&](const auto &o) { step(o); }, op.payload);
      if (const auto *run = op.as<RunUntilWallMovedOp>())
        wallRun_ = run;
      if (isRun(op)) {
        Phase &p = scene.phases[phase++];
        fill(p);
        program |= p.features;
        wallRun_ = nullptr;
      }
    }
    program |= oneOff_;
    if (scene.phases.empty())
      program |= current();
    scene.features = program;
    scene.analysed = true;
  }

private:
  void step(const StartSceneOp &) {}
  void step(const RestoreOp &o) {
    restored_ = true;
    walls_.clear();
    velocitySet_ = true; // the checkpoint's velocities are not followed
    if (!o.state) {
      // Not read at compile time: the checkpoint's own settings hold until a SET.
      stateKnown_ = diskSet_ = gravitySet_ = false;
      parallelBonds_ = contactBonds_ = true;
      fixedAxes_ = kAxisX | kAxisY | kAxisSpin;
      return;
    }
    const RestoredState &s = *o.state;
    stateKnown_ = diskSet_ = gravitySet_ = true;
    disk_ = s.disk;
    gx_ = s.gx;
    gy_ = s.gy;
    parallelBonds_ = s.parallelBonds;
    contactBonds_ = s.contactBonds;
    fixedAxes_ = s.fixedAxes;
    for (const RestoredState::Wall &w : s.walls)
      walls_[w.id] = {w.xv, w.yv, w.fric};
  }
  void step(const CreateWallOp &o) { walls_[o.id] = {0, 0, o.fric}; }
  void step(const ModifyWallOp &o) {
    WallState &wall = walls_[o.id];
    wall.xv = o.xv.value_or(wall.xv);
    wall.yv = o.yv.value_or(wall.yv);
    wall.fric = o.fric.value_or(wall.fric);
  }
  void step(const CreateBondsOp &o) {
    (o.kind == CreateBondsOp::Kind::Parallel ? parallelBonds_ : contactBonds_) = true;
  }
  void step(const BreakBondsOp &o) {
    if (o.selector.all())
      parallelBonds_ = contactBonds_ = false;
  }
  void step(const FixOp &o) { fixedAxes_ |= o.axes; }
  void step(const FreeOp &o) {
    if (o.selector.all())
      fixedAxes_ &= ~o.axes;
  }
  void step(const SetVelocityOp &o) {
    auto nonZero = [](const std::optional<double> &v) { return v && *v != 0; };
    velocitySet_ = velocitySet_ || nonZero(o.xv) || nonZero(o.yv) || nonZero(o.spin);
  }
  void step(const ExportOp &) { oneOff_.exportFile = true; }
  void step(const SaveOp &) { oneOff_.saveFile = true; }
  void step(const HistoryOp &) { history_ = true; }
  void step(const PlotOp &) { oneOff_.plot = true; }
  void step(const SetParamOp &o) {
    using Key = SetParamOp::Key;
    switch (o.key) {
    case Key::Dt: dt_ = {TimeStep::Fixed, o.value}; break;
    case Key::Frac: dt_ = {TimeStep::Frac, o.value}; break;
    case Key::Gravity:
      gx_ = o.value;
      gy_ = o.value2;
      gravitySet_ = true;
      break;
    case Key::Disk:
      disk_ = o.value != 0;
      diskSet_ = true;
      break;
    case Key::SaveInterval: savInterval_ = o.value > 0; break;
    case Key::PrintInterval: printInterval_ = o.value > 0; break;
    case Key::PsInterval: psInterval_ = o.value > 0; break;
    case Key::VtkInterval: vtkInterval_ = o.value > 0; break;
    case Key::StepBar:
    case Key::Seed: break;
    }
  }
  template <class T> void step(const T &) {}

  /// The features in force now, apart from what the material table decides.
  FeatureSet current() const {
    FeatureSet f;
    f.parallelBonds = parallelBonds_;
    f.contactBonds = contactBonds_;
    f.walls = stateKnown_ ? static_cast<int>(walls_.size()) : -1;
    for (const auto &[id, wall] : walls_) {
      f.movingWalls = f.movingWalls || wall.xv != 0 || wall.yv != 0;
      f.friction = f.friction || wall.fric != 0;
    }
    f.movingWalls = f.movingWalls || !stateKnown_;
    f.fixedParticles = fixedAxes_ != 0;
    f.prescribedVelocity = f.fixedParticles && velocitySet_;
    f.gravity = gx_ != 0 || gy_ != 0 || !gravitySet_;
    f.diskMass = disk_ || !diskSet_;
    f.sphereMass = !disk_ || !diskSet_;
    f.fracTimeStep = dt_.kind == TimeStep::Frac;
    f.restored = restored_;
    f.history = history_;
    f.savOutput = savInterval_;
    f.printOutput = printInterval_;
    f.psOutput = psInterval_;
    f.vtkOutput = vtkInterval_;
    if (wallRun_) {
      auto on = [](const std::optional<double> &v) { return v && *v > 0; };
      f.savOutput |= on(wallRun_->save);
      f.printOutput |= on(wallRun_->print);
      f.psOutput |= on(wallRun_->ps);
      f.vtkOutput |= on(wallRun_->vtk);
    }
    return f;
  }

  void fill(Phase &phase) const {
    FeatureSet f = current();
    const MaterialTable &m = phase.materials;
    const ParamState &model = m[MaterialParam::Model];
    f.hertz = model.kind == ParamState::Varying || (model.kind == ParamState::Uniform && model.value != 0);
    f.linear = !(model.kind == ParamState::Uniform && model.value != 0);
    f.damping = mayBeNonZero(m[MaterialParam::Damp]);
    f.friction = f.friction || mayBeNonZero(m[MaterialParam::Fric]);
    phase.features = f;
    phase.dt = dt_;
    phase.gx = gx_;
    phase.gy = gy_;
    phase.gravityKnown = gravitySet_;
  }

  std::map<int, WallState> walls_;
  bool restored_ = false, parallelBonds_ = false, contactBonds_ = false;
  bool stateKnown_ = true; // false after RES of a checkpoint not read at compile time
  unsigned fixedAxes_ = 0;
  bool velocitySet_ = false;
  double gx_ = 0, gy_ = 0; // m/s²
  bool disk_ = true, history_ = false;
  bool diskSet_ = true, gravitySet_ = true; // false after RES of an unread checkpoint until a SET says
  bool savInterval_ = false, printInterval_ = false, psInterval_ = false, vtkInterval_ = false;
  TimeStep dt_;
  FeatureSet oneOff_;
  const RunUntilWallMovedOp *wallRun_ = nullptr;
};

} // namespace

std::unique_ptr<ScenePass> createFeatureSetPass() { return std::make_unique<FeatureSetPass>(); }

} // namespace vbox::ir
