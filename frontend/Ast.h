//===- Ast.h - the syntax tree of a VBOX script (LANGUAGE.md §2-§6) -------===//
// One node type per command (Commands.def), each with the SourceRange of the
// whole line and of every value, so that the checker and later stages can point
// at the exact token. Values are as written (SI units, numbers as doubles);
// nothing here is checked for meaning: that is the Checker's job.
//
// Invariant: when Command::hadParseError is false, every field the command's
// grammar requires is set (the optional<> wrappers exist for recovery only).
#pragma once

#include "SourceManager.h"

#include <array>
#include <iosfwd>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vbox {

enum class CommandKind {
#define COMMAND(KIND, FULL, SHORT, PARSE) KIND,
#include "Commands.def"
};
const char *commandName(CommandKind k); // the full word, "BALL"

enum class Keyword {
#define KEYWORD(ENUM, SPELLING) ENUM,
#include "Keywords.def"
};
const char *keywordName(Keyword k); // "DENSITY"

/// A number as written.
struct Num {
  double value = 0;
  SourceRange range;
};

/// A whole number (an integral float such as 100000.0 is accepted).
struct Int {
  int64_t value = 0;
  SourceRange range;
};

/// A word as written: group names, file names (case kept).
struct Word {
  std::string text;
  SourceRange range;
};

struct Point {
  Num x, y;
  SourceRange range;
};

/// COLOR by word or index; index 0..9 (Colours.def).
struct Colour {
  int index = 0;
  SourceRange range;
};
const char *colourName(int index); // "black"

/// A keyword that takes no value (HERTZ, FIX's x y spin).
struct Flag {
  SourceRange range;
};

/// One step of an expression in reverse Polish order.
struct ExprOp {
  enum Kind { Number, Left, Right, Bottom, Top, Add, Sub, Mul, Div, Negate } kind = Number;
  double value = 0; // for Number
};

/// A coordinate in GEN and RANGE: a number, or an expression over {left} {right}
/// {bottom} (the BOX bounds) and {top} (top of the pile when the command runs).
struct Coord {
  double value = 0;          // the number, when `expr` is empty
  std::vector<ExprOp> expr;  // reverse Polish; empty for a plain number
  SourceRange range;
  bool isExpression() const { return !expr.empty(); }
  bool dependsOnTop() const;
};

struct IntervalExpr {
  Coord low, high;
  SourceRange range;
};

/// One term of a RANGE: a rectangle (X and/or Y interval), P4, ELLIPSE or GROUP.
struct RangeTerm {
  enum Kind { Rect, P4, Ellipse, Group } kind = Rect;
  std::optional<IntervalExpr> x, y;  // Rect
  std::array<Point, 4> corners;  // P4, as written (counter-clockwise required)
  Point centre;                  // Ellipse
  Num a, b;                      // Ellipse semi-axes along x and y
  Word group;                    // Group
  SourceRange range;
};

enum class RangeOp { And, Or };

/// terms[0] ops[0] terms[1] ops[1] ... evaluated left to right (LANGUAGE.md §6).
struct RangeExpr {
  std::vector<RangeTerm> terms;
  std::vector<RangeOp> ops;
  SourceRange range;
};

struct Command {
  CommandKind kind;
  SourceRange range;     // the whole command, name to last token
  SourceRange nameRange; // the command word as written
  bool hadParseError = false;
  explicit Command(CommandKind k) : kind(k) {}
  virtual ~Command() = default;
};

template <CommandKind K> struct CommandOf : Command {
  static constexpr CommandKind Kind = K;
  CommandOf() : Command(K) {}
  static bool classof(const Command *c) { return c->kind == K; }
};

/// dyn_cast in the LLVM manner: null when `c` is not a T.
template <class T> const T *asCommand(const Command *c) {
  return c && T::classof(c) ? static_cast<const T *>(c) : nullptr;
}

/// START
struct StartCmd : CommandOf<CommandKind::Start> {};

/// RES[TORE] file.sav
struct RestoreCmd : CommandOf<CommandKind::Restore> {
  std::optional<Word> file;
};

/// LOA[D] file [SCALE <f>] [X <f> <f>] [Y <f> <f>]
struct LoadCmd : CommandOf<CommandKind::Load> {
  std::optional<Word> file;
  std::optional<Num> scale;
  std::optional<IntervalExpr> x, y;
};

/// BOX LEFT <f> RIGHT <f> BOTTOM <f> HEIGHT <f> [KN <f>] [KS <f>] [FRIC <f>]
struct BoxCmd : CommandOf<CommandKind::Box> {
  std::optional<Num> left, right, bottom, height, kn, ks, fric;
};

/// WAL[L] ID <i> NODES (x1 y1) (x2 y2) [KN] [KS] [FRIC] [COLOR]   creates;
/// WAL[L] ID <i> [XV] [YV] [FRIC] [KN] [KS] [COLOR]               modifies.
struct WallCmd : CommandOf<CommandKind::Wall> {
  std::optional<Int> id;
  std::optional<std::array<Point, 2>> nodes;
  SourceRange nodesRange;
  std::optional<Num> kn, ks, fric, xv, yv;
  std::optional<Colour> colour;
  bool creates() const { return nodes.has_value(); }
};

/// BAL[L] ID <i> X <f> Y <f> RAD <f> [COLOR <c>] [GROUP <s>]
struct BallCmd : CommandOf<CommandKind::Ball> {
  std::optional<Int> id;
  std::optional<Num> x, y, rad;
  std::optional<Colour> colour;
  std::optional<Word> group;
};

/// GEN NUM <i> RAD DISCRETE <f>... X (<f> <f>) Y (<f> <f>) [COLOR <c>] [GROUP <s>]
struct GenCmd : CommandOf<CommandKind::Gen> {
  std::optional<Int> num;
  std::vector<Num> radii;
  SourceRange radRange;
  std::optional<IntervalExpr> x, y;
  std::optional<Colour> colour;
  std::optional<Word> group;
};

/// GLI[NE] P1 (x y) P2 (x y) RAD <f> [KN] [KS] [FRIC] [COLOR] [GROUP] [CRATIO <f>]
struct GlineCmd : CommandOf<CommandKind::Gline> {
  std::optional<Point> p1, p2;
  std::optional<Num> rad, kn, ks, fric, cratio;
  std::optional<Colour> colour;
  std::optional<Word> group;
};

/// DEL RANGE ...
struct DelCmd : CommandOf<CommandKind::Del> {
  std::optional<RangeExpr> selection; // the RANGE clause
};

/// EXP[XYR] file [GROUP] [RANGE ...]
struct ExpCmd : CommandOf<CommandKind::Exp> {
  std::optional<Word> file;
  std::optional<Flag> withGroup;
  std::optional<RangeExpr> selection; // the RANGE clause
};

/// SAV[E] file.sav
struct SaveCmd : CommandOf<CommandKind::Save> {
  std::optional<Word> file;
};

enum class OnOff { Off, On };

/// SET key value [key value ...]   (LANGUAGE.md §4)
struct SetCmd : CommandOf<CommandKind::Set> {
  std::optional<Num> dt, frac;
  std::optional<Point> gravity;
  std::optional<OnOff> disk;
  SourceRange diskRange;
  std::optional<Int> stepbar, save, print, ps, vtk, seed;
};

/// TOLERATE [<f>]: the value is optional (manual: `tolerate rext 0.8`).
struct OptionalNum {
  std::optional<Num> value;
  SourceRange range; // the keyword
};

/// PRO[P] key value ... [RANGE ...]   (LANGUAGE.md §5; each key sets only itself)
struct PropCmd : CommandOf<CommandKind::Prop> {
  std::optional<Num> density, fric, shear, poiss, damp, kn, ks;
  std::optional<Flag> hertz;
  std::optional<Num> ebmod, gbmod, tstrength, sstrength, rext, nBond, sBond;
  std::optional<OptionalNum> tolerate;
  std::optional<Num> xv, yv, spin;
  std::optional<Colour> colour;
  std::optional<Word> group;
  std::optional<RangeExpr> selection; // the RANGE clause
  bool setsElasticBond() const { return ebmod || gbmod || tstrength || sstrength; }
  bool setsContactBond() const { return nBond || sBond; }
};

/// BON[D] BREAK [RANGE ...]
struct BondCmd : CommandOf<CommandKind::Bond> {
  std::optional<Flag> breakWord;
  std::optional<RangeExpr> selection; // the RANGE clause
};

/// FIX [x] [y] [spin] [RANGE ...]  and  FREE [x] [y] [spin] [RANGE ...]
template <CommandKind K> struct FixityCmd : CommandOf<K> {
  std::optional<Flag> x, y, spin;
  std::optional<RangeExpr> selection; // the RANGE clause
};
using FixCmd = FixityCmd<CommandKind::Fix>;
using FreeCmd = FixityCmd<CommandKind::Free>;

/// INI[T] [XV <f>] [YV <f>] [SPIN <f>] [RANGE ...]
struct IniCmd : CommandOf<CommandKind::Ini> {
  std::optional<Num> xv, yv, spin;
  std::optional<RangeExpr> selection; // the RANGE clause
};

/// CYC <i>
struct CycCmd : CommandOf<CommandKind::Cyc> {
  std::optional<Int> steps;
};

enum class HistQuantity { Step, Time, Kinetic, Bonds, Residual, WallXForce, WallYForce, WallXDisp, WallYDisp };
const char *histQuantityName(HistQuantity q);

/// HIST ID <i> INTERVAL <i> (STEP | TIME | KINETIC | BONDS | RESIDUAL
///                          | WALL <i> (XFORCE | YFORCE | XDISP | YDISP))
struct HistCmd : CommandOf<CommandKind::Hist> {
  std::optional<Int> id, interval, wallId;
  std::optional<HistQuantity> quantity;
  SourceRange quantityRange;
};

/// PLOT <id-y> <id-x>
struct PlotCmd : CommandOf<CommandKind::Plot> {
  std::optional<Int> yId, xId;
};

/// IMP[LE] WALL ID <i> [XMOVE <f>] [YMOVE <f>] [SAVE <f>] [PRINT <f>] [PS <f>] [VTK <f>]
struct ImpleCmd : CommandOf<CommandKind::Imple> {
  std::optional<Int> wallId;
  std::optional<Num> xmove, ymove, save, print, ps, vtk;
};

/// STOP
struct StopCmd : CommandOf<CommandKind::Stop> {};

/// One parsed script.
struct Program {
  FileId file = 0;
  std::vector<std::unique_ptr<Command>> commands;
  SourceLoc endLoc; // end of the buffer, for "missing STOP"
  unsigned parseErrors = 0; // errors the lexer and parser reported for this buffer
};

/// Prints the tree, one line per node with `@line:col` (tests: --emit=ast).
void dumpAst(const Program &program, const SourceManager &sm, std::ostream &os);

} // namespace vbox
