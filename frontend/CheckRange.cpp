//===- CheckRange.cpp - RANGE terms and {..} expressions (LANGUAGE.md §1, §6) -===//
#include "CheckerImpl.h"

#include "Spelling.h"
#include "select/Selector.h"

#include <cmath>

namespace vbox {

std::optional<double> Checker::evaluate(const Coord &c, bool report) {
  if (!c.isExpression()) return c.value;
  std::vector<double> stack;
  for (const ExprOp &op : c.expr) {
    double v = 0;
    switch (op.kind) {
    case ExprOp::Number: stack.push_back(op.value); continue;
    case ExprOp::Top: return std::nullopt; // the pile's top is known when the command runs
    case ExprOp::Left:
    case ExprOp::Right:
    case ExprOp::Bottom:
      if (!box_) {
        if (report) {
          const char *name = op.kind == ExprOp::Left ? "left" : op.kind == ExprOp::Right ? "right" : "bottom";
          diags_.report(c.range.begin, diag::err_expression_needs_box) << name << c.range;
        }
        return std::nullopt;
      }
      stack.push_back(op.kind == ExprOp::Left ? box_->left : op.kind == ExprOp::Right ? box_->right : box_->bottom);
      continue;
    case ExprOp::Negate: stack.back() = -stack.back(); continue;
    case ExprOp::Add:
    case ExprOp::Sub:
    case ExprOp::Mul:
    case ExprOp::Div: {
      double b = stack.back();
      stack.pop_back();
      double a = stack.back();
      v = op.kind == ExprOp::Add ? a + b : op.kind == ExprOp::Sub ? a - b : op.kind == ExprOp::Mul ? a * b : a / b;
      stack.back() = v;
      continue;
    }
    }
  }
  if (stack.size() != 1 || !std::isfinite(stack.back())) {
    if (report) diags_.report(c.range.begin, diag::err_expression_not_finite) << sm_.text(c.range) << c.range;
    return std::nullopt;
  }
  return stack.back();
}

void Checker::checkInterval(const IntervalExpr &iv, const char *axis) {
  std::optional<double> lo = evaluate(iv.low, true), hi = evaluate(iv.high, true);
  if (!lo || !hi) return;
  if (std::optional<InputError> err = validateInterval(axis, Interval{*lo, *hi}))
    diags_.report(iv.low.range.begin, diag::err_interval_invalid) << err->message << iv.low.range << iv.high.range;
}

void Checker::checkRange(const RangeExpr &range) {
  for (const RangeTerm &t : range.terms) {
    switch (t.kind) {
    case RangeTerm::Rect:
      if (t.x) checkInterval(*t.x, "x");
      if (t.y) checkInterval(*t.y, "y");
      break;
    case RangeTerm::P4: {
      double x[4], y[4];
      for (int i = 0; i < 4; ++i) x[i] = t.corners[i].x.value, y[i] = t.corners[i].y.value;
      if (std::optional<InputError> err = validateQuad(x, y))
        diags_.report(t.range.begin, diag::err_p4_invalid) << err->message << t.range;
      break;
    }
    case RangeTerm::Ellipse:
      if (!(t.a.value > 0)) diags_.report(t.a.range.begin, diag::err_not_positive) << "ELLIPSE a" << t.a.value << t.a.range;
      if (!(t.b.value > 0)) diags_.report(t.b.range.begin, diag::err_not_positive) << "ELLIPSE b" << t.b.value << t.b.range;
      break;
    case RangeTerm::Group: {
      auto it = groups_.find(toLower(t.group.text));
      if (it != groups_.end()) {
        it->second.used = true;
      } else if (!facts_.restoredState) {
        diags_.report(t.group.range.begin, diag::err_group_not_assigned) << t.group.text << t.group.range;
        std::vector<std::string_view> known;
        for (const std::string &k : groupOrder_) known.emplace_back(groups_[k].spelling);
        std::string near = nearestSpelling(t.group.text, known);
        if (!near.empty())
          diags_.report(t.group.range.begin, diag::note_did_you_mean) << near
                                                                       << FixIt::replace(t.group.range, near);
      }
      break;
    }
    }
  }
}

void rangeReach(const Population &pop, const std::optional<RangeExpr> &range, bool &may, bool &all) {
  may = all = true;
  if (!range) return;
  for (size_t t = 0; t < range->terms.size(); ++t) {
    const RangeTerm &term = range->terms[t];
    bool m = true, a = false;
    if (term.kind == RangeTerm::Group) {
      std::string g = toLower(term.group.text);
      m = pop.anyGroup || pop.groups.count(g) != 0;
      a = !pop.anyGroup && m && pop.groups.size() == 1;
    }
    if (t == 0) may = m, all = a;
    else if (range->ops[t - 1] == RangeOp::And) may = may && m, all = all && a;
    else may = may || m, all = all || a;
  }
}

} // namespace vbox
