// Printer: the stable text form of the Scene IR (`vboxc --emit-scene`), one op per line with
// its script line, then the analyses per run phase when they have run.
#include "ir/Printer.h"

#include <type_traits>

namespace vbox::ir {
namespace {

std::string num(double value) { return formatNumber(value); }

std::string point(double x, double y) { return "(" + num(x) + " " + num(y) + ")"; }

std::string range(const Range &r) { return "[" + r.lo.str() + ", " + r.hi.str() + ")"; }

std::string groupName(const Scene &scene, int group) {
  if (group == kNoGroup)
    return "none";
  if (group < 0 || static_cast<std::size_t>(group) >= scene.groups.size())
    return "<bad group " + std::to_string(group) + ">";
  return scene.groups[group];
}

std::string axes(unsigned mask) {
  std::string text;
  if (mask & kAxisX)
    text += " x";
  if (mask & kAxisY)
    text += " y";
  if (mask & kAxisSpin)
    text += " spin";
  return text.empty() ? " none" : text;
}

/// Appends ` key value` for each present optional.
struct Fields {
  std::string text;
  Fields &add(const char *key, const std::optional<double> &value) {
    if (value)
      text += std::string(" ") + key + " " + num(*value);
    return *this;
  }
  Fields &add(const char *key, double value) { return add(key, std::optional<double>(value)); }
  Fields &word(const std::string &words) {
    text += " " + words;
    return *this;
  }
};

std::string opText(const Scene &scene, const Op &op) {
  std::string head = op.valid() ? opMnemonic(op.kind()) : "<invalid>";
  Fields f;
  auto colourAndGroup = [&](int colour, int group) {
    f.add("colour", colour);
    if (group != kNoGroup)
      f.word("group " + groupName(scene, group));
  };
  auto selector = [&](const Selector &s) { f.word("range " + printSelector(scene, s)); };

  std::visit(
      [&](const auto &o) {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, RestoreOp>) {
          f.word("\"" + o.path + "\"");
          f.word(o.state ? "read " + std::to_string(o.state->particles) + " particles"
                         : std::string("unread"));
        } else if constexpr (std::is_same_v<T, SaveOp>) {
          f.word("\"" + o.path + "\"");
        } else if constexpr (std::is_same_v<T, LoadOp>) {
          f.word("\"" + o.path + "\"").add("scale", o.scale);
          if (o.x)
            f.word("x " + range(*o.x));
          if (o.y)
            f.word("y " + range(*o.y));
        } else if constexpr (std::is_same_v<T, SetBoxOp>) {
          f.add("left", o.left).add("right", o.right).add("bottom", o.bottom).add("height", o.height);
          f.add("kn", o.kn).add("ks", o.ks).add("fric", o.fric);
        } else if constexpr (std::is_same_v<T, CreateWallOp>) {
          f.add("id", o.id).word(point(o.x1, o.y1) + " -> " + point(o.x2, o.y2));
          f.add("kn", o.kn).add("ks", o.ks).add("fric", o.fric).add("colour", o.colour);
        } else if constexpr (std::is_same_v<T, ModifyWallOp>) {
          f.add("id", o.id).add("xv", o.xv).add("yv", o.yv).add("fric", o.fric);
          f.add("kn", o.kn).add("ks", o.ks);
          if (o.colour)
            f.add("colour", *o.colour);
        } else if constexpr (std::is_same_v<T, CreateBallOp>) {
          f.add("id", o.id).word("at " + point(o.x, o.y)).add("rad", o.radius);
          colourAndGroup(o.colour, o.group);
        } else if constexpr (std::is_same_v<T, GenerateOp>) {
          std::string radii;
          for (double r : o.radii)
            radii += (radii.empty() ? "" : " ") + num(r);
          f.word("num " + std::to_string(o.requested) + " rad (" + radii + ")");
          f.word("x " + range(o.x) + " y " + range(o.y));
          colourAndGroup(o.colour, o.group);
        } else if constexpr (std::is_same_v<T, GenerateLineOp>) {
          f.word(point(o.x1, o.y1) + " -> " + point(o.x2, o.y2)).add("rad", o.radius);
          f.add("kn", o.kn).add("ks", o.ks).add("fric", o.fric).add("cratio", o.cratio);
          colourAndGroup(o.colour, o.group);
        } else if constexpr (std::is_same_v<T, SetPropertiesOp>) {
          f.add("density", o.density).add("fric", o.fric).add("damp", o.damp);
          f.add("kn", o.kn).add("ks", o.ks).add("shear", o.shear).add("poiss", o.poiss);
          if (o.model)
            f.word(std::string("model ") + contactModelName(*o.model));
          if (o.colour)
            f.add("colour", *o.colour);
          if (o.group)
            f.word("group " + groupName(scene, *o.group));
          selector(o.selector);
        } else if constexpr (std::is_same_v<T, CreateBondsOp>) {
          if (o.kind == CreateBondsOp::Kind::Parallel) {
            f.word("parallel").add("ebmod", o.ebmod).add("gbmod", o.gbmod);
            f.add("tstrength", o.tstrength).add("sstrength", o.sstrength);
          } else {
            f.word("contact").add("n_bond", o.nbond).add("s_bond", o.sbond);
          }
          f.add("tolerate", o.tolerate).add("rext", o.rext);
          selector(o.selector);
        } else if constexpr (std::is_same_v<T, BreakBondsOp> || std::is_same_v<T, DeleteOp>) {
          selector(o.selector);
        } else if constexpr (std::is_same_v<T, FixOp> || std::is_same_v<T, FreeOp>) {
          f.text += axes(o.axes);
          selector(o.selector);
        } else if constexpr (std::is_same_v<T, SetVelocityOp>) {
          f.add("xv", o.xv).add("yv", o.yv).add("spin", o.spin);
          selector(o.selector);
        } else if constexpr (std::is_same_v<T, ExportOp>) {
          f.word("\"" + o.path + "\"");
          if (o.withGroup)
            f.word("with-group");
          selector(o.selector);
        } else if constexpr (std::is_same_v<T, SetParamOp>) {
          f.word(setParamName(o.key));
          if (o.key == SetParamOp::Key::Gravity)
            f.word(point(o.value, o.value2));
          else if (o.key == SetParamOp::Key::Disk)
            f.word(o.value != 0 ? "on" : "off");
          else
            f.word(num(o.value));
        } else if constexpr (std::is_same_v<T, RunOp>) {
          f.word(std::to_string(o.steps) + " steps");
        } else if constexpr (std::is_same_v<T, RunUntilWallMovedOp>) {
          f.add("wall", o.wall).add("xmove", o.xmove).add("ymove", o.ymove);
          f.add("save", o.save).add("print", o.print).add("ps", o.ps).add("vtk", o.vtk);
        } else if constexpr (std::is_same_v<T, HistoryOp>) {
          f.add("id", o.id).add("interval", static_cast<double>(o.interval));
          f.word(histQuantityName(o.quantity));
          if (isWallQuantity(o.quantity))
            f.add("wall", o.wall);
        } else if constexpr (std::is_same_v<T, PlotOp>) {
          f.add("y", o.yId).add("x", o.xId);
        }
      },
      op.payload);
  return head + f.text;
}

std::string timeStepText(const TimeStep &dt) {
  switch (dt.kind) {
  case TimeStep::Unset: return "dt unset";
  case TimeStep::Fixed: return "dt " + num(dt.value);
  case TimeStep::Frac: return "dt frac " + num(dt.value);
  }
  return "";
}

const char *const kVerdicts[] = {"stable", "warned", "refused", "unknown"};

/// `critical 0.0494 s, safe 0.0349 s, dt 0.05 s stable (what limits it)`; without a DT
/// (SET FRAC) no verdict.
std::string stabilityText(const StabilitySummary &s) {
  if (!s.estimated)
    return "no estimate" + (s.reason.empty() ? std::string() : ": " + s.reason);
  std::string text = "critical " + num(s.critical) + " s, safe " + num(s.safeStep) + " s";
  if (s.dt)
    text += std::string(", dt ") + num(*s.dt) + " s " + kVerdicts[s.verdict];
  return text + (s.reason.empty() ? std::string() : " (" + s.reason + ")");
}

/// `wall 1: 0.1 m per step, smallest radius 60 m, stable`.
std::string wallSpeedText(const WallSpeedCheck &w) {
  return "wall " + std::to_string(w.wall) + ": " + num(w.travelPerStep) + " m per step, smallest radius " +
         num(w.minRadius) + " m, " + kVerdicts[w.verdict];
}

} // namespace

std::string printSelector(const Scene &scene, const Selector &selector) {
  if (selector.all())
    return "all";
  std::string text;
  for (std::size_t i = 0; i < selector.terms.size(); ++i) {
    const SelectorTerm &term = selector.terms[i];
    if (i > 0)
      text += term.join == SelectorTerm::Join::And ? " and " : " or ";
    switch (term.kind) {
    case SelectorTerm::Kind::Box:
      if (term.x)
        text += "x " + range(*term.x);
      if (term.x && term.y)
        text += " ";
      if (term.y)
        text += "y " + range(*term.y);
      break;
    case SelectorTerm::Kind::Quad:
      text += "p4";
      for (int k = 0; k < 4; ++k)
        text += " " + point(term.qx[k], term.qy[k]);
      break;
    case SelectorTerm::Kind::Ellipse:
      text += "ellipse " + point(term.ex, term.ey) + " " + num(term.ea) + " " + num(term.eb);
      break;
    case SelectorTerm::Kind::Group:
      text += "group " + groupName(scene, term.group);
      break;
    }
  }
  return text;
}

std::string printScene(const Scene &scene) {
  std::string out = "scene \"" + scene.name + "\"\n";
  for (std::size_t i = 0; i < scene.groups.size(); ++i)
    out += "group " + std::to_string(i) + " \"" + scene.groups[i] + "\"\n";
  for (const Op &op : scene.ops) {
    out += "  " + opText(scene, op);
    if (op.loc.line != 0)
      out += "  # line " + std::to_string(op.loc.line);
    out += "\n";
  }
  if (!scene.analysed)
    return out;
  for (std::size_t i = 0; i < scene.phases.size(); ++i) {
    const Phase &phase = scene.phases[i];
    const Op &op = scene.ops[phase.op];
    out += "phase " + std::to_string(i) + ": " + opText(scene, op) + ", " + timeStepText(phase.dt);
    if (op.loc.line != 0)
      out += "  # line " + std::to_string(op.loc.line);
    out += "\n  features: " + phase.features.str() + "\n";
    out += "  materials: " + phase.materials.str() + "\n";
    out += "  stability: " + stabilityText(phase.stability) + "\n";
    for (const WallSpeedCheck &wall : phase.stability.walls)
      out += "  stability: " + wallSpeedText(wall) + "\n";
  }
  out += "program features: " + scene.features.str() + "\n";
  return out;
}

} // namespace vbox::ir
