// BuildScene: the Scene IR of a checked VBOX program (frontend/Checker.h), in resolved form:
// SI values, defaults filled, groups as indices, BOX bounds folded into expressions.
#include "ir/BuildScene.h"

#include "Checker.h"
#include "ir/RestoredState.h"

#include <cassert>

namespace vbox::ir {
namespace {

class Builder {
public:
  Builder(const CheckedProgram &checked, const SourceManager &sm) : checked_(checked), sm_(sm) {}

  Scene build(const std::string &name) {
    scene_.name = name;
    for (const auto &command : checked_.program.commands) {
      loc_ = location(command->range);
      switch (command->kind) {
#define COMMAND(Kind, Full, Short, Parse)                                                         \
  case CommandKind::Kind:                                                                         \
    add##Kind(*static_cast<const Kind##Type *>(command.get()));                                   \
    break;
#include "Commands.def"
      }
    }
    return std::move(scene_);
  }

private:
  // AST node type of each command kind, for the dispatch above.
  using StartType = StartCmd;
  using RestoreType = RestoreCmd;
  using LoadType = LoadCmd;
  using BoxType = BoxCmd;
  using WallType = WallCmd;
  using BallType = BallCmd;
  using GenType = GenCmd;
  using GlineType = GlineCmd;
  using DelType = DelCmd;
  using ExpType = ExpCmd;
  using SaveType = SaveCmd;
  using SetType = SetCmd;
  using PropType = PropCmd;
  using BondType = BondCmd;
  using FixType = FixCmd;
  using FreeType = FreeCmd;
  using IniType = IniCmd;
  using CycType = CycCmd;
  using HistType = HistCmd;
  using PlotType = PlotCmd;
  using ImpleType = ImpleCmd;
  using StopType = StopCmd;

  Location location(SourceRange range) const {
    const PresumedLoc p = sm_.decode(range.begin);
    return {p.line, p.column, range.begin.raw()};
  }

  template <class T> void add(T op) { scene_.add(std::move(op), loc_); }

  static std::optional<double> num(const std::optional<Num> &n) {
    return n ? std::optional<double>(n->value) : std::nullopt;
  }
  static double num(const std::optional<Num> &n, double fallback) {
    return n ? n->value : fallback;
  }
  static int colour(const std::optional<Colour> &c) { return c ? c->index : kDefaultColour; }
  int group(const std::optional<Word> &g) { return g ? scene_.group(g->text) : kNoGroup; }

  /// A GEN/RANGE coordinate; {left}/{right}/{bottom} fold to the BOX when it is known.
  Value coord(const Coord &c) const {
    if (!c.isExpression())
      return Value(c.value);
    std::vector<ValueStep> steps;
    for (const ExprOp &op : c.expr) {
      ValueStep step;
      switch (op.kind) {
      case ExprOp::Number: step = {ValueStep::Number, op.value}; break;
      case ExprOp::Left: step = box_ ? ValueStep{ValueStep::Number, box_->left} : ValueStep{ValueStep::Left}; break;
      case ExprOp::Right: step = box_ ? ValueStep{ValueStep::Number, box_->right} : ValueStep{ValueStep::Right}; break;
      case ExprOp::Bottom: step = box_ ? ValueStep{ValueStep::Number, box_->bottom} : ValueStep{ValueStep::Bottom}; break;
      case ExprOp::Top: step = {ValueStep::Top}; break;
      case ExprOp::Add: step = {ValueStep::Add}; break;
      case ExprOp::Sub: step = {ValueStep::Sub}; break;
      case ExprOp::Mul: step = {ValueStep::Mul}; break;
      case ExprOp::Div: step = {ValueStep::Div}; break;
      case ExprOp::Negate: step = {ValueStep::Negate}; break;
      }
      steps.push_back(step);
    }
    return Value::expression(std::move(steps));
  }
  Range range(const vbox::IntervalExpr &i) const { return {coord(i.low), coord(i.high)}; }

  Selector selector(const std::optional<RangeExpr> &expr) {
    Selector s;
    if (!expr)
      return s;
    for (std::size_t i = 0; i < expr->terms.size(); ++i) {
      const RangeTerm &t = expr->terms[i];
      SelectorTerm term;
      if (i > 0)
        term.join = expr->ops[i - 1] == RangeOp::And ? SelectorTerm::Join::And : SelectorTerm::Join::Or;
      switch (t.kind) {
      case RangeTerm::Rect:
        term.kind = SelectorTerm::Kind::Box;
        if (t.x)
          term.x = range(*t.x);
        if (t.y)
          term.y = range(*t.y);
        break;
      case RangeTerm::P4:
        term.kind = SelectorTerm::Kind::Quad;
        for (int k = 0; k < 4; ++k) {
          term.qx[k] = t.corners[k].x.value;
          term.qy[k] = t.corners[k].y.value;
        }
        break;
      case RangeTerm::Ellipse:
        term.kind = SelectorTerm::Kind::Ellipse;
        term.ex = t.centre.x.value;
        term.ey = t.centre.y.value;
        term.ea = t.a.value;
        term.eb = t.b.value;
        break;
      case RangeTerm::Group:
        term.kind = SelectorTerm::Kind::Group;
        term.group = scene_.group(t.group.text);
        break;
      }
      s.terms.push_back(std::move(term));
    }
    return s;
  }

  static unsigned axes(const std::optional<Flag> &x, const std::optional<Flag> &y,
                       const std::optional<Flag> &spin) {
    unsigned mask = (x ? kAxisX : 0u) | (y ? kAxisY : 0u) | (spin ? kAxisSpin : 0u);
    return mask == 0 ? (kAxisX | kAxisY | kAxisSpin) : mask; // no component named: all
  }

  void addStart(const StartCmd &) { add(StartSceneOp{}); }
  void addRestore(const RestoreCmd &c) {
    // The checkpoint as the checker decoded it; one it could not read is unknown here.
    RestoreOp op{c.file->text, std::nullopt};
    for (const RestoreFacts &r : checked_.facts.restores)
      if (r.command == &c)
        op = {r.path, restoredState(r.checkpoint, r.path)};
    box_.reset();
    add(std::move(op));
  }
  void addLoad(const LoadCmd &c) {
    LoadOp op;
    op.path = c.file->text;
    for (const LoadFacts &l : checked_.facts.loads)
      if (l.command == &c)
        op.path = l.path;
    op.scale = num(c.scale, 1.0);
    if (c.x)
      op.x = range(*c.x);
    if (c.y)
      op.y = range(*c.y);
    add(std::move(op));
  }
  void addBox(const BoxCmd &c) {
    SetBoxOp op{num(c.left, 0), num(c.right, 0), num(c.bottom, 0), num(c.height, 0),
                num(c.kn, 0), num(c.ks, 0), num(c.fric, 0)};
    box_ = op;
    add(op);
  }
  void addWall(const WallCmd &c) {
    const int id = static_cast<int>(c.id->value);
    if (c.creates()) {
      const auto &n = *c.nodes;
      add(CreateWallOp{id, n[0].x.value, n[0].y.value, n[1].x.value, n[1].y.value, num(c.kn, 0),
                       num(c.ks, 0), num(c.fric, 0), colour(c.colour)});
      return;
    }
    ModifyWallOp op;
    op.id = id;
    op.xv = num(c.xv);
    op.yv = num(c.yv);
    op.fric = num(c.fric);
    op.kn = num(c.kn);
    op.ks = num(c.ks);
    if (c.colour)
      op.colour = c.colour->index;
    add(op);
  }
  void addBall(const BallCmd &c) {
    add(CreateBallOp{static_cast<int>(c.id->value), c.x->value, c.y->value, c.rad->value,
                     colour(c.colour), group(c.group)});
  }
  void addGen(const GenCmd &c) {
    GenerateOp op;
    op.requested = c.num->value;
    for (const Num &r : c.radii)
      op.radii.push_back(r.value);
    op.x = range(*c.x);
    op.y = range(*c.y);
    op.colour = colour(c.colour);
    op.group = group(c.group);
    add(std::move(op));
  }
  void addGline(const GlineCmd &c) {
    GenerateLineOp op;
    op.x1 = c.p1->x.value;
    op.y1 = c.p1->y.value;
    op.x2 = c.p2->x.value;
    op.y2 = c.p2->y.value;
    op.radius = c.rad->value;
    op.kn = num(c.kn);
    op.ks = num(c.ks);
    op.fric = num(c.fric);
    op.colour = colour(c.colour);
    op.group = group(c.group);
    op.cratio = num(c.cratio, kDefaultGlineCratio);
    add(op);
  }
  void addDel(const DelCmd &c) { add(DeleteOp{selector(c.selection)}); }
  void addExp(const ExpCmd &c) { add(ExportOp{c.file->text, c.withGroup.has_value(), selector(c.selection)}); }
  void addSave(const SaveCmd &c) { add(SaveOp{c.file->text}); }
  void addSet(const SetCmd &c) {
    using Key = SetParamOp::Key;
    if (c.disk)
      add(SetParamOp{Key::Disk, *c.disk == OnOff::On ? 1.0 : 0.0});
    if (c.dt)
      add(SetParamOp{Key::Dt, c.dt->value});
    if (c.frac)
      add(SetParamOp{Key::Frac, c.frac->value});
    if (c.gravity)
      add(SetParamOp{Key::Gravity, c.gravity->x.value, c.gravity->y.value});
    auto steps = [&](Key key, const std::optional<Int> &value) {
      if (value)
        add(SetParamOp{key, static_cast<double>(value->value)});
    };
    steps(Key::StepBar, c.stepbar);
    steps(Key::SaveInterval, c.save);
    steps(Key::PrintInterval, c.print);
    steps(Key::PsInterval, c.ps);
    steps(Key::VtkInterval, c.vtk);
    steps(Key::Seed, c.seed);
  }
  void addProp(const PropCmd &c) {
    const Selector sel = selector(c.selection);
    SetPropertiesOp props;
    props.selector = sel;
    props.density = num(c.density);
    props.fric = num(c.fric);
    props.damp = num(c.damp);
    props.kn = num(c.kn);
    props.ks = num(c.ks);
    props.shear = num(c.shear);
    props.poiss = num(c.poiss);
    // The linear form names KN/KS, the Hertz form says HERTZ (LANGUAGE.md §5).
    if (c.hertz)
      props.model = ContactModel::Hertz;
    else if (c.kn || c.ks)
      props.model = ContactModel::Linear;
    if (c.colour)
      props.colour = c.colour->index;
    if (c.group)
      props.group = scene_.group(c.group->text);
    if (props.density || props.fric || props.damp || props.kn || props.ks || props.shear ||
        props.poiss || props.model || props.colour || props.group)
      add(props);
    const double tolerate =
        c.tolerate && c.tolerate->value ? c.tolerate->value->value : kDefaultBondTolerate;
    if (c.setsElasticBond()) {
      CreateBondsOp bonds;
      bonds.kind = CreateBondsOp::Kind::Parallel;
      bonds.selector = sel;
      bonds.ebmod = num(c.ebmod, 0);
      bonds.gbmod = num(c.gbmod, 0);
      bonds.tstrength = num(c.tstrength, 0);
      bonds.sstrength = num(c.sstrength, 0);
      bonds.tolerate = tolerate;
      bonds.rext = num(c.rext, kDefaultBondRext);
      add(bonds);
    }
    if (c.setsContactBond()) {
      CreateBondsOp bonds;
      bonds.kind = CreateBondsOp::Kind::Contact;
      bonds.selector = sel;
      bonds.nbond = num(c.nBond, 0);
      bonds.sbond = num(c.sBond, 0);
      bonds.tolerate = tolerate;
      bonds.rext = num(c.rext, kDefaultBondRext);
      add(bonds);
    }
    if (c.xv || c.yv || c.spin)
      add(SetVelocityOp{num(c.xv), num(c.yv), num(c.spin), sel});
  }
  void addBond(const BondCmd &c) { add(BreakBondsOp{selector(c.selection)}); }
  void addFix(const FixCmd &c) { add(FixOp{axes(c.x, c.y, c.spin), selector(c.selection)}); }
  void addFree(const FreeCmd &c) { add(FreeOp{axes(c.x, c.y, c.spin), selector(c.selection)}); }
  void addIni(const IniCmd &c) { add(SetVelocityOp{num(c.xv), num(c.yv), num(c.spin), selector(c.selection)}); }
  void addCyc(const CycCmd &c) {
    addCheckedTimeStep(c);
    add(RunOp{c.steps->value});
  }
  void addHist(const HistCmd &c) {
    HistoryOp op;
    op.id = static_cast<int>(c.id->value);
    op.interval = c.interval->value;
    switch (*c.quantity) {
    case vbox::HistQuantity::Step: op.quantity = ir::HistQuantity::Step; break;
    case vbox::HistQuantity::Time: op.quantity = ir::HistQuantity::Time; break;
    case vbox::HistQuantity::Kinetic: op.quantity = ir::HistQuantity::Kinetic; break;
    case vbox::HistQuantity::Bonds: op.quantity = ir::HistQuantity::Bonds; break;
    case vbox::HistQuantity::Residual: op.quantity = ir::HistQuantity::Residual; break;
    case vbox::HistQuantity::WallXForce: op.quantity = ir::HistQuantity::WallXForce; break;
    case vbox::HistQuantity::WallYForce: op.quantity = ir::HistQuantity::WallYForce; break;
    case vbox::HistQuantity::WallXDisp: op.quantity = ir::HistQuantity::WallXDisp; break;
    case vbox::HistQuantity::WallYDisp: op.quantity = ir::HistQuantity::WallYDisp; break;
    }
    op.wall = c.wallId ? static_cast<int>(c.wallId->value) : 0;
    add(op);
  }
  void addPlot(const PlotCmd &c) {
    add(PlotOp{static_cast<int>(c.yId->value), static_cast<int>(c.xId->value)});
  }
  void addImple(const ImpleCmd &c) {
    addCheckedTimeStep(c);
    RunUntilWallMovedOp op;
    op.wall = static_cast<int>(c.wallId->value);
    op.xmove = num(c.xmove, 0);
    op.ymove = num(c.ymove, 0);
    op.save = num(c.save);
    op.print = num(c.print);
    op.ps = num(c.ps);
    op.vtk = num(c.vtk);
    add(op);
  }
  void addStop(const StopCmd &) { add(StopOp{}); }

  /// The checker's estimate and verdicts for run command `c` (one entry per CYC and IMPLE,
  /// in order), in the IR's terms.
  void addCheckedTimeStep(const Command &c) {
    const std::vector<RunPhaseFacts> &phases = checked_.facts.phases;
    const std::size_t k = scene_.checkedTimeSteps.size();
    StabilitySummary s;
    // The checker checks every CYC and IMPLE of an accepted program, in order.
    assert(k < phases.size() && phases[k].command == &c && "one checked phase per run command");
    if (k >= phases.size() || phases[k].command != &c) {
      s.reason = "the checker recorded no time-step check for this run";
      scene_.checkedTimeSteps.push_back(std::move(s));
      return;
    }
    const RunPhaseFacts &facts = phases[k];
    s.dt = facts.dt;
    if (facts.estimate) {
      s.estimated = true;
      s.critical = facts.estimate->critical;
      s.safeStep = facts.estimate->safeStep;
      s.reason = facts.estimate->reason;
    } else {
      s.reason = "no particles whose materials the checker knows (none yet, or a checkpoint "
                 "without particles)";
    }
    if (facts.verdict)
      s.verdict = verdict<StabilitySummary>(*facts.verdict);
    for (const WallSpeedFacts &w : facts.wallSpeeds)
      s.walls.push_back({static_cast<int>(w.wall), w.travelPerStep, w.minRadius,
                         verdict<WallSpeedCheck>(w.verdict)});
    scene_.checkedTimeSteps.push_back(std::move(s));
  }
  template <class T> static typename T::Verdict verdict(stability::Verdict v) {
    switch (v) {
    case stability::Verdict::Stable: return T::Stable;
    case stability::Verdict::Warned: return T::Warned;
    case stability::Verdict::Refused: return T::Refused;
    }
    return T::Stable;
  }

  const CheckedProgram &checked_;
  const SourceManager &sm_;
  Scene scene_;
  Location loc_;
  std::optional<SetBoxOp> box_;
};

} // namespace

Scene buildScene(const CheckedProgram &checked, const SourceManager &sm, const std::string &name) {
  assert(checked.ok && "buildScene needs a program the checker accepted");
  return Builder(checked, sm).build(name);
}

} // namespace vbox::ir
