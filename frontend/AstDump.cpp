//===- AstDump.cpp - a readable print of the AST (--emit=ast) -------------===//
// One line per command: `Name @line:col key=value ...`, in grammar order, so
// FileCheck tests can pin what the parser understood.
#include "Ast.h"
#include "Diagnostic.h"

#include <ostream>

namespace vbox {

namespace {
class AstPrinter {
public:
  AstPrinter(const SourceManager &sm, std::ostream &os) : sm_(sm), os_(os) {}

  void print(const Program &p) {
    os_ << "Program " << sm_.bufferName(p.file) << "\n";
    for (const auto &c : p.commands) command(*c);
  }

private:
  void at(SourceRange r) {
    PresumedLoc l = sm_.decode(r.begin);
    os_ << " @" << l.line << ":" << l.column;
  }
  void num(const char *k, const std::optional<Num> &n) {
    if (n) os_ << " " << k << "=" << formatNumber(n->value);
  }
  void integer(const char *k, const std::optional<Int> &n) {
    if (n) os_ << " " << k << "=" << n->value;
  }
  void word(const char *k, const std::optional<Word> &w) {
    if (w) os_ << " " << k << "=" << w->text;
  }
  void flag(const char *k, bool on) {
    if (on) os_ << " " << k;
  }
  void colour(const std::optional<Colour> &c) {
    if (c) os_ << " color=" << colourName(c->index);
  }
  void point(const char *k, const std::optional<Point> &p) {
    if (p) os_ << " " << k << "=(" << formatNumber(p->x.value) << " " << formatNumber(p->y.value) << ")";
  }
  void coord(const Coord &c) {
    if (!c.isExpression()) {
      os_ << formatNumber(c.value);
      return;
    }
    os_ << "{";
    bool first = true;
    for (const ExprOp &op : c.expr) {
      if (!first) os_ << " ";
      first = false;
      switch (op.kind) {
      case ExprOp::Number: os_ << formatNumber(op.value); break;
      case ExprOp::Left: os_ << "left"; break;
      case ExprOp::Right: os_ << "right"; break;
      case ExprOp::Bottom: os_ << "bottom"; break;
      case ExprOp::Top: os_ << "top"; break;
      case ExprOp::Add: os_ << "+"; break;
      case ExprOp::Sub: os_ << "-"; break;
      case ExprOp::Mul: os_ << "*"; break;
      case ExprOp::Div: os_ << "/"; break;
      case ExprOp::Negate: os_ << "neg"; break;
      }
    }
    os_ << "}";
  }
  void interval(const char *k, const std::optional<IntervalExpr> &iv) {
    if (!iv) return;
    os_ << " " << k << "=(";
    coord(iv->low);
    os_ << " ";
    coord(iv->high);
    os_ << ")";
  }
  void range(const std::optional<RangeExpr> &r) {
    if (!r) return;
    os_ << " range=[";
    for (size_t i = 0; i < r->terms.size(); ++i) {
      if (i) os_ << (r->ops[i - 1] == RangeOp::And ? " and " : " or ");
      const RangeTerm &t = r->terms[i];
      switch (t.kind) {
      case RangeTerm::Rect:
        os_ << "rect";
        interval("x", t.x);
        interval("y", t.y);
        break;
      case RangeTerm::P4:
        os_ << "p4";
        for (const Point &p : t.corners) os_ << " (" << formatNumber(p.x.value) << " " << formatNumber(p.y.value) << ")";
        break;
      case RangeTerm::Ellipse:
        os_ << "ellipse (" << formatNumber(t.centre.x.value) << " " << formatNumber(t.centre.y.value) << ") a="
            << formatNumber(t.a.value) << " b=" << formatNumber(t.b.value);
        break;
      case RangeTerm::Group: os_ << "group " << t.group.text; break;
      }
    }
    os_ << "]";
  }

  void command(const Command &c) {
    os_ << "  " << commandName(c.kind);
    at(c.range);
    if (auto *r = asCommand<RestoreCmd>(&c)) word("file", r->file);
    if (auto *l = asCommand<LoadCmd>(&c)) {
      word("file", l->file);
      num("scale", l->scale);
      interval("x", l->x);
      interval("y", l->y);
    }
    if (auto *b = asCommand<BoxCmd>(&c)) {
      num("left", b->left), num("right", b->right), num("bottom", b->bottom), num("height", b->height);
      num("kn", b->kn), num("ks", b->ks), num("fric", b->fric);
    }
    if (auto *w = asCommand<WallCmd>(&c)) {
      integer("id", w->id);
      if (w->nodes)
        os_ << " nodes=(" << formatNumber((*w->nodes)[0].x.value) << " " << formatNumber((*w->nodes)[0].y.value)
            << ")(" << formatNumber((*w->nodes)[1].x.value) << " " << formatNumber((*w->nodes)[1].y.value) << ")";
      num("kn", w->kn), num("ks", w->ks), num("fric", w->fric), num("xv", w->xv), num("yv", w->yv);
      colour(w->colour);
    }
    if (auto *b = asCommand<BallCmd>(&c)) {
      integer("id", b->id), num("x", b->x), num("y", b->y), num("rad", b->rad);
      colour(b->colour);
      word("group", b->group);
    }
    if (auto *g = asCommand<GenCmd>(&c)) {
      integer("num", g->num);
      if (!g->radii.empty()) {
        os_ << " rad=discrete(";
        for (size_t i = 0; i < g->radii.size(); ++i) os_ << (i ? " " : "") << formatNumber(g->radii[i].value);
        os_ << ")";
      }
      interval("x", g->x), interval("y", g->y);
      colour(g->colour);
      word("group", g->group);
    }
    if (auto *g = asCommand<GlineCmd>(&c)) {
      point("p1", g->p1), point("p2", g->p2), num("rad", g->rad), num("kn", g->kn), num("ks", g->ks);
      num("fric", g->fric);
      colour(g->colour);
      word("group", g->group);
      num("cratio", g->cratio);
    }
    if (auto *d = asCommand<DelCmd>(&c)) range(d->selection);
    if (auto *e = asCommand<ExpCmd>(&c)) {
      word("file", e->file);
      flag("group", e->withGroup.has_value());
      range(e->selection);
    }
    if (auto *s = asCommand<SaveCmd>(&c)) word("file", s->file);
    if (auto *s = asCommand<SetCmd>(&c)) {
      num("dt", s->dt), point("gravity", s->gravity);
      if (s->disk) os_ << " disk=" << (*s->disk == OnOff::On ? "on" : "off");
      integer("stepbar", s->stepbar), integer("save", s->save), integer("print", s->print);
      integer("ps", s->ps), integer("vtk", s->vtk), integer("seed", s->seed), num("frac", s->frac);
    }
    if (auto *p = asCommand<PropCmd>(&c)) {
      num("density", p->density), num("fric", p->fric), num("shear", p->shear), num("poiss", p->poiss);
      num("damp", p->damp);
      flag("hertz", p->hertz.has_value());
      num("kn", p->kn), num("ks", p->ks), num("ebmod", p->ebmod), num("gbmod", p->gbmod);
      num("tstrength", p->tstrength), num("sstrength", p->sstrength);
      if (p->tolerate) {
        os_ << " tolerate";
        if (p->tolerate->value) os_ << "=" << formatNumber(p->tolerate->value->value);
      }
      num("rext", p->rext), num("n_bond", p->nBond), num("s_bond", p->sBond);
      colour(p->colour);
      word("group", p->group);
      num("xv", p->xv), num("yv", p->yv), num("spin", p->spin);
      range(p->selection);
    }
    if (auto *b = asCommand<BondCmd>(&c)) {
      flag("break", b->breakWord.has_value());
      range(b->selection);
    }
    if (auto *f = asCommand<FixCmd>(&c)) {
      flag("x", f->x.has_value()), flag("y", f->y.has_value()), flag("spin", f->spin.has_value());
      range(f->selection);
    }
    if (auto *f = asCommand<FreeCmd>(&c)) {
      flag("x", f->x.has_value()), flag("y", f->y.has_value()), flag("spin", f->spin.has_value());
      range(f->selection);
    }
    if (auto *i = asCommand<IniCmd>(&c)) {
      num("xv", i->xv), num("yv", i->yv), num("spin", i->spin);
      range(i->selection);
    }
    if (auto *cy = asCommand<CycCmd>(&c)) integer("steps", cy->steps);
    if (auto *h = asCommand<HistCmd>(&c)) {
      integer("id", h->id), integer("interval", h->interval), integer("wall", h->wallId);
      if (h->quantity) os_ << " quantity=" << histQuantityName(*h->quantity);
    }
    if (auto *p = asCommand<PlotCmd>(&c)) integer("y", p->yId), integer("x", p->xId);
    if (auto *im = asCommand<ImpleCmd>(&c)) {
      integer("wall", im->wallId), num("xmove", im->xmove), num("ymove", im->ymove), num("save", im->save);
      num("print", im->print), num("ps", im->ps), num("vtk", im->vtk);
    }
    if (c.hadParseError) os_ << " <parse-error>";
    os_ << "\n";
  }

  const SourceManager &sm_;
  std::ostream &os_;
};
} // namespace

void dumpAst(const Program &program, const SourceManager &sm, std::ostream &os) {
  AstPrinter(sm, os).print(program);
}

} // namespace vbox
