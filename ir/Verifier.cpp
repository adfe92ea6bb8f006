// Verifier: the Scene IR's structural invariants, checked after building and before
// codegen, so a builder bug is reported at its op and never reaches LLVM.
#include "ir/Verifier.h"

#include "ir/Passes.h"

#include <cmath>
#include <set>
#include <type_traits>

namespace vbox::ir {
namespace {

class Checker {
public:
  Checker(const Scene &scene, std::vector<Issue> &issues) : scene_(scene), issues_(issues) {}

  bool run() {
    const std::size_t before = issues_.size();
    if (scene_.ops.empty()) {
      error({}, "scene has no ops");
      return false;
    }
    const Op &first = scene_.ops.front();
    if (!first.as<StartSceneOp>() && !first.as<RestoreOp>() && !first.as<LoadOp>())
      error(first.loc, "scene must begin with start, restore or load");
    bool stopped = false;
    for (const Op &op : scene_.ops) {
      if (stopped)
        error(op.loc, "op after stop");
      if (!op.valid()) {
        error(op.loc, "op without a kind");
        continue;
      }
      std::visit([&](const auto &o) { check(op.loc, o); }, op.payload);
      stopped = stopped || op.as<StopOp>();
    }
    return issues_.size() == before;
  }

private:
  void error(Location loc, std::string message) {
    issues_.push_back({Issue::Error, loc, std::move(message)});
  }

  void finite(Location loc, const char *what, double value) {
    if (!std::isfinite(value))
      error(loc, std::string(what) + " is not a finite number");
  }
  void positive(Location loc, const char *what, double value) {
    if (!(value > 0) || !std::isfinite(value))
      error(loc, std::string(what) + " must be positive, is " + formatNumber(value));
  }
  void nonNegative(Location loc, const char *what, const std::optional<double> &value) {
    if (value && (!(*value >= 0) || !std::isfinite(*value)))
      error(loc, std::string(what) + " must not be negative, is " + formatNumber(*value));
  }
  void colour(Location loc, int value) {
    if (value < 0 || value > 9)
      error(loc, "colour " + std::to_string(value) + " is not in 0..9");
  }
  void group(Location loc, int value) {
    if (value != kNoGroup && (value < 0 || static_cast<std::size_t>(value) >= scene_.groups.size()))
      error(loc, "group index " + std::to_string(value) + " is not in the group table");
  }
  void range(Location loc, const char *axis, const Range &r) {
    auto lo = r.lo.literal(), hi = r.hi.literal();
    if (lo && hi && !(*lo < *hi))
      error(loc, std::string(axis) + " range [" + r.lo.str() + ", " + r.hi.str() + ") is empty");
  }
  void selector(Location loc, const Selector &s) {
    for (const SelectorTerm &term : s.terms) {
      switch (term.kind) {
      case SelectorTerm::Kind::Box:
        if (!term.x && !term.y)
          error(loc, "range box term has neither x nor y");
        if (term.x)
          range(loc, "x", *term.x);
        if (term.y)
          range(loc, "y", *term.y);
        break;
      case SelectorTerm::Kind::Quad: {
        double area = 0;
        for (int k = 0; k < 4; ++k)
          area += term.qx[k] * term.qy[(k + 1) % 4] - term.qx[(k + 1) % 4] * term.qy[k];
        if (!(area > 0))
          error(loc, "range p4 is not counter-clockwise");
        break;
      }
      case SelectorTerm::Kind::Ellipse:
        positive(loc, "ellipse a", term.ea);
        positive(loc, "ellipse b", term.eb);
        break;
      case SelectorTerm::Kind::Group:
        if (term.group == kNoGroup)
          error(loc, "range group term without a group");
        group(loc, term.group);
        break;
      }
    }
  }
  void wallExists(Location loc, int id) {
    if (!restored_ && !walls_.count(id))
      error(loc, "wall " + std::to_string(id) + " is used before it is created");
  }
  void timeStepSet(Location loc) {
    if (!restored_ && !timeStep_)
      error(loc, "run before a time step is set (set dt or set frac)");
  }

  void check(Location, const std::monostate &) {}
  void check(Location, const StartSceneOp &) {}
  void check(Location, const RestoreOp &) { restored_ = true; }
  void check(Location loc, const LoadOp &o) {
    positive(loc, "load scale", o.scale);
    if (o.x)
      range(loc, "x", *o.x);
    if (o.y)
      range(loc, "y", *o.y);
  }
  void check(Location loc, const SetBoxOp &o) {
    if (!(o.left < o.right))
      error(loc, "box left must be below right");
    positive(loc, "box height", o.height);
    nonNegative(loc, "box kn", o.kn);
    nonNegative(loc, "box ks", o.ks);
    nonNegative(loc, "box fric", o.fric);
  }
  void check(Location loc, const CreateWallOp &o) {
    if (!walls_.insert(o.id).second)
      error(loc, "wall " + std::to_string(o.id) + " is created twice");
    if (o.x1 == o.x2 && o.y1 == o.y2)
      error(loc, "wall " + std::to_string(o.id) + " has zero length");
    for (double v : {o.x1, o.y1, o.x2, o.y2})
      finite(loc, "wall node", v);
    nonNegative(loc, "wall kn", o.kn);
    nonNegative(loc, "wall ks", o.ks);
    nonNegative(loc, "wall fric", o.fric);
    colour(loc, o.colour);
  }
  void check(Location loc, const ModifyWallOp &o) {
    wallExists(loc, o.id);
    nonNegative(loc, "wall kn", o.kn);
    nonNegative(loc, "wall ks", o.ks);
    nonNegative(loc, "wall fric", o.fric);
    if (o.colour)
      colour(loc, *o.colour);
  }
  void check(Location loc, const CreateBallOp &o) {
    positive(loc, "ball radius", o.radius);
    colour(loc, o.colour);
    group(loc, o.group);
  }
  void check(Location loc, const GenerateOp &o) {
    if (o.requested <= 0)
      error(loc, "generate asks for no particles");
    if (o.radii.empty())
      error(loc, "generate has no radii");
    for (double r : o.radii)
      positive(loc, "generate radius", r);
    range(loc, "x", o.x);
    range(loc, "y", o.y);
    colour(loc, o.colour);
    group(loc, o.group);
  }
  void check(Location loc, const GenerateLineOp &o) {
    positive(loc, "gline radius", o.radius);
    if (!(o.cratio > 0 && o.cratio <= 1))
      error(loc, "gline cratio must be in (0, 1]");
    colour(loc, o.colour);
    group(loc, o.group);
  }
  void check(Location loc, const SetPropertiesOp &o) {
    selector(loc, o.selector);
    if (o.density)
      positive(loc, "density", *o.density);
    nonNegative(loc, "fric", o.fric);
    if (o.damp && !(*o.damp >= 0 && *o.damp < 1))
      error(loc, "damp must be in [0, 1)");
    nonNegative(loc, "kn", o.kn);
    nonNegative(loc, "ks", o.ks);
    nonNegative(loc, "shear", o.shear);
    if (o.poiss && !(*o.poiss > -1 && *o.poiss < 0.5))
      error(loc, "poiss must be in (-1, 0.5)");
    if (o.colour)
      colour(loc, *o.colour);
    if (o.group)
      group(loc, *o.group);
  }
  void check(Location loc, const CreateBondsOp &o) {
    selector(loc, o.selector);
    for (double v : {o.ebmod, o.gbmod, o.tstrength, o.sstrength, o.nbond, o.sbond, o.tolerate})
      nonNegative(loc, "bond parameter", v);
    positive(loc, "bond rext", o.rext);
  }
  void check(Location loc, const BreakBondsOp &o) { selector(loc, o.selector); }
  void check(Location loc, const FixOp &o) { axesAndSelector(loc, o.axes, o.selector); }
  void check(Location loc, const FreeOp &o) { axesAndSelector(loc, o.axes, o.selector); }
  void axesAndSelector(Location loc, unsigned axes, const Selector &s) {
    if (axes == 0 || (axes & ~(kAxisX | kAxisY | kAxisSpin)))
      error(loc, "fix/free needs some of x, y, spin");
    selector(loc, s);
  }
  void check(Location loc, const SetVelocityOp &o) {
    if (!o.xv && !o.yv && !o.spin)
      error(loc, "velocity sets nothing");
    selector(loc, o.selector);
  }
  void check(Location loc, const DeleteOp &o) { selector(loc, o.selector); }
  void check(Location loc, const ExportOp &o) {
    if (o.path.empty())
      error(loc, "export without a file name");
    selector(loc, o.selector);
  }
  void check(Location loc, const SetParamOp &o) {
    using Key = SetParamOp::Key;
    switch (o.key) {
    case Key::Dt:
      positive(loc, "dt", o.value);
      timeStep_ = true;
      break;
    case Key::Frac:
      positive(loc, "frac", o.value);
      timeStep_ = true;
      break;
    case Key::Gravity:
      finite(loc, "gravity x", o.value);
      finite(loc, "gravity y", o.value2);
      break;
    case Key::Disk:
      if (o.value != 0 && o.value != 1)
        error(loc, "disk is on (1) or off (0)");
      break;
    case Key::StepBar:
    case Key::SaveInterval:
    case Key::PrintInterval:
    case Key::PsInterval:
    case Key::VtkInterval:
      if (o.value != std::floor(o.value) || (o.value < 1 && o.value != -1))
        error(loc, std::string(setParamName(o.key)) + " must be a step count or -1 (off)");
      break;
    case Key::Seed:
      finite(loc, "seed", o.value);
      break;
    }
  }
  void check(Location loc, const RunOp &o) {
    if (o.steps < 0)
      error(loc, "run with a negative step count");
    timeStepSet(loc);
  }
  void check(Location loc, const RunUntilWallMovedOp &o) {
    wallExists(loc, o.wall);
    if (!(std::hypot(o.xmove, o.ymove) > 0))
      error(loc, "run.wall needs a distance to move");
    for (const auto &interval : {o.save, o.print, o.ps, o.vtk})
      if (interval && !(*interval > 0 || *interval == -1))
        error(loc, "run.wall output interval must be positive or -1 (off)");
    timeStepSet(loc);
  }
  void check(Location loc, const SaveOp &o) {
    if (o.path.empty())
      error(loc, "save without a file name");
  }
  void check(Location loc, const HistoryOp &o) {
    if (o.interval < 1)
      error(loc, "history interval must be at least one step");
    if (!histories_.insert(o.id).second)
      error(loc, "history " + std::to_string(o.id) + " is defined twice");
    if (isWallQuantity(o.quantity))
      wallExists(loc, o.wall);
  }
  void check(Location loc, const PlotOp &o) {
    for (int id : {o.yId, o.xId})
      if (!histories_.count(id))
        error(loc, "plot of history " + std::to_string(id) + ", which is not defined before it");
  }
  void check(Location, const StopOp &) {}

  const Scene &scene_;
  std::vector<Issue> &issues_;
  std::set<int> walls_, histories_;
  bool restored_ = false, timeStep_ = false;
};

class VerifierPass final : public ScenePass {
public:
  const char *name() const override { return "verify"; }
  void run(Scene &scene, std::vector<Issue> &issues) override { verifyScene(scene, issues); }
};

} // namespace

bool verifyScene(const Scene &scene, std::vector<Issue> &issues) {
  return Checker(scene, issues).run();
}

std::unique_ptr<ScenePass> createVerifierPass() { return std::make_unique<VerifierPass>(); }

} // namespace vbox::ir
