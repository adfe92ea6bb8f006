// Selector: building, validating and evaluating RANGE terms (LANGUAGE.md §6).
#include "select/Selector.h"

#include <cassert>
#include <cmath>
#include <utility>

namespace vbox {

namespace {

/// Twice the signed area of triangle (a, b, p): > 0 when p is left of a->b. The smaller
/// endpoint (lexicographic) is always the base, so edge (a, b) and edge (b, a) give exactly
/// opposite values: two quads sharing an edge agree, bit for bit, on which side a point is.
double orient(double ax, double ay, double bx, double by, double px, double py) {
  const bool swapped = bx < ax || (bx == ax && by < ay);
  if (swapped) {
    std::swap(ax, bx);
    std::swap(ay, by);
  }
  const double d = (bx - ax) * (py - ay) - (px - ax) * (by - ay);
  return swapped ? -d : d;
}

int sign(double v) { return (v > 0) - (v < 0); }

/// Does p lie on segment a-b, given that it is collinear with it?
bool onSegment(double ax, double ay, double bx, double by, double px, double py) {
  return std::fmin(ax, bx) <= px && px <= std::fmax(ax, bx) && std::fmin(ay, by) <= py &&
         py <= std::fmax(ay, by);
}

/// Do closed segments a-b and c-d share any point (crossing, touching or overlapping)?
bool segmentsMeet(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                  double dy) {
  const int o1 = sign(orient(ax, ay, bx, by, cx, cy));
  const int o2 = sign(orient(ax, ay, bx, by, dx, dy));
  const int o3 = sign(orient(cx, cy, dx, dy, ax, ay));
  const int o4 = sign(orient(cx, cy, dx, dy, bx, by));
  if (o1 * o2 < 0 && o3 * o4 < 0)
    return true;
  return (o1 == 0 && onSegment(ax, ay, bx, by, cx, cy)) ||
         (o2 == 0 && onSegment(ax, ay, bx, by, dx, dy)) ||
         (o3 == 0 && onSegment(cx, cy, dx, dy, ax, ay)) ||
         (o4 == 0 && onSegment(cx, cy, dx, dy, bx, by));
}

bool inInterval(Interval v, double c) { return v.lo <= c && c < v.hi; }

/// Winding number test with half-open crossing rules (Sunday): an upward edge counts when p
/// is strictly left of it, a downward edge when strictly right, and an edge's upper end is
/// excluded. For a counter-clockwise simple quad this puts points on the left and bottom
/// edges inside and points on the right and top edges outside, like [lo, hi) intervals.
bool inQuad(const double (&qx)[4], const double (&qy)[4], double px, double py) {
  int winding = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    if (qy[i] <= py) {
      if (qy[j] > py && orient(qx[i], qy[i], qx[j], qy[j], px, py) > 0)
        ++winding;
    } else if (qy[j] <= py && orient(qx[i], qy[i], qx[j], qy[j], px, py) < 0) {
      --winding;
    }
  }
  return winding != 0;
}

bool inEllipse(const Selector::Term& t, double px, double py) {
  const double u = (px - t.ex) / t.ea;
  const double v = (py - t.ey) / t.eb;
  return u * u + v * v <= 1.0;
}

bool termContains(const Selector::Term& t, double px, double py, std::int32_t group) {
  switch (t.kind) {
  case Selector::Kind::Box:
    return (!t.hasX || inInterval(t.x, px)) && (!t.hasY || inInterval(t.y, py));
  case Selector::Kind::Quad:
    return inQuad(t.qx, t.qy, px, py);
  case Selector::Kind::Ellipse:
    return inEllipse(t, px, py);
  case Selector::Kind::Group:
    assert(t.groupIndex != kNoGroup && "Selector::resolveGroups() not called");
    return group == t.groupIndex;
  }
  return false;
}

std::string pointText(double x, double y) {
  std::string s(1, '(');
  io::appendNumber(s, x);
  s += ' ';
  io::appendNumber(s, y);
  s += ')';
  return s;
}

} // namespace

bool sameGroupName(std::string_view a, std::string_view b) {
  if (a.size() != b.size())
    return false;
  auto lower = [](unsigned char c) { return (c >= 'A' && c <= 'Z') ? c + ('a' - 'A') : c; };
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(static_cast<unsigned char>(a[i])) != lower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::optional<InputError> validateInterval(const char* axis, Interval v) {
  if (!std::isfinite(v.lo) || !std::isfinite(v.hi))
    return InputError{std::string("range ") + axis + " bounds must be finite numbers"};
  if (!(v.lo < v.hi))
    return InputError{std::string("range ") + axis + " (" + numberText(v.lo) + " " +
                      numberText(v.hi) +
                      ") is empty: the first bound must be below the second (intervals are "
                      "[min, max))"};
  return std::nullopt;
}

std::optional<InputError> validateQuad(const double (&x)[4], const double (&y)[4]) {
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      return InputError{"P4 vertex " + std::to_string(i + 1) + " is not a finite point"};
  const bool crossA = segmentsMeet(x[0], y[0], x[1], y[1], x[2], y[2], x[3], y[3]);
  const bool crossB = segmentsMeet(x[1], y[1], x[2], y[2], x[3], y[3], x[0], y[0]);
  if (crossA || crossB) {
    const char* which = crossA ? "edges 1-2 and 3-4" : "edges 2-3 and 4-1";
    return InputError{std::string("P4 is self-intersecting (") + which +
                      " meet); give the four corners in counter-clockwise order around the "
                      "region"};
  }
  double twiceArea = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) & 3;
    twiceArea += x[i] * y[j] - x[j] * y[i];
  }
  if (twiceArea < 0)
    return InputError{"P4 vertices are in clockwise order; RANGE P4 needs them counter-"
                      "clockwise: write " +
                      pointText(x[0], y[0]) + " " + pointText(x[3], y[3]) + " " +
                      pointText(x[2], y[2]) + " " + pointText(x[1], y[1])};
  if (!(twiceArea > 0))
    return InputError{"P4 has zero area (its four points are collinear)"};
  return std::nullopt;
}

std::optional<InputError> Selector::addBox(std::optional<Interval> x, std::optional<Interval> y,
                                           Join join) {
  if (!x && !y)
    return InputError{"range box needs an x interval, a y interval, or both"};
  if (x)
    if (auto err = validateInterval("x", *x))
      return err;
  if (y)
    if (auto err = validateInterval("y", *y))
      return err;
  Term t;
  t.kind = Kind::Box;
  t.join = join;
  t.hasX = x.has_value();
  t.hasY = y.has_value();
  if (x)
    t.x = *x;
  if (y)
    t.y = *y;
  terms_.push_back(std::move(t));
  return std::nullopt;
}

std::optional<InputError> Selector::addQuad(const double (&x)[4], const double (&y)[4],
                                            Join join) {
  if (auto err = validateQuad(x, y))
    return err;
  Term t;
  t.kind = Kind::Quad;
  t.join = join;
  for (int i = 0; i < 4; ++i) {
    t.qx[i] = x[i];
    t.qy[i] = y[i];
  }
  terms_.push_back(std::move(t));
  return std::nullopt;
}

std::optional<InputError> Selector::addEllipse(double x0, double y0, double a, double b,
                                               Join join) {
  if (!std::isfinite(x0) || !std::isfinite(y0))
    return InputError{"ellipse centre must be a finite point"};
  if (!std::isfinite(a) || !std::isfinite(b) || !(a > 0) || !(b > 0))
    return InputError{"ellipse semi-axes must be positive and finite (got a = " + numberText(a) +
                      ", b = " + numberText(b) + ")"};
  Term t;
  t.kind = Kind::Ellipse;
  t.join = join;
  t.ex = x0;
  t.ey = y0;
  t.ea = a;
  t.eb = b;
  terms_.push_back(std::move(t));
  return std::nullopt;
}

std::optional<InputError> Selector::addGroup(std::string name, Join join) {
  if (name.empty())
    return InputError{"range group needs a group name"};
  Term t;
  t.kind = Kind::Group;
  t.join = join;
  t.groupName = std::move(name);
  terms_.push_back(std::move(t));
  return std::nullopt;
}

std::optional<InputError> Selector::resolveGroups(std::span<const std::string> groupNames) {
  for (Term& t : terms_) {
    if (t.kind != Kind::Group)
      continue;
    t.groupIndex = kNoGroup;
    for (std::size_t g = 0; g < groupNames.size(); ++g)
      if (sameGroupName(groupNames[g], t.groupName)) {
        t.groupIndex = static_cast<std::int32_t>(g);
        break;
      }
    if (t.groupIndex == kNoGroup)
      return InputError{"group '" + t.groupName +
                        "' is used in RANGE but no particle was ever assigned to it (GEN, "
                        "BALL, GLINE, LOAD or PROP GROUP create groups)"};
  }
  return std::nullopt;
}

bool Selector::contains(double x, double y, std::int32_t group) const {
  if (terms_.empty())
    return true;
  bool in = termContains(terms_[0], x, y, group);
  for (std::size_t i = 1; i < terms_.size(); ++i) {
    if (terms_[i].join == Join::And)
      in = in && termContains(terms_[i], x, y, group);
    else
      in = in || termContains(terms_[i], x, y, group);
  }
  return in;
}

void Selector::select(std::span<const double> x, std::span<const double> y,
                      std::span<const std::int32_t> group, std::vector<std::size_t>& out) const {
  assert(x.size() == y.size() && x.size() == group.size());
  out.clear();
  if (terms_.empty()) {
    out.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      out[i] = i;
    return;
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    if (contains(x[i], y[i], group[i]))
      out.push_back(i);
}

std::string Selector::str() const {
  if (terms_.empty())
    return "all";
  std::string s;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const Term& t = terms_[i];
    if (i > 0)
      s += t.join == Join::And ? " and " : " or ";
    switch (t.kind) {
    case Kind::Box:
      if (t.hasX)
        s += "x [" + numberText(t.x.lo) + ", " + numberText(t.x.hi) + ")";
      if (t.hasX && t.hasY)
        s += " ";
      if (t.hasY)
        s += "y [" + numberText(t.y.lo) + ", " + numberText(t.y.hi) + ")";
      break;
    case Kind::Quad:
      s += "p4";
      for (int k = 0; k < 4; ++k) {
        s += ' ';
        s += pointText(t.qx[k], t.qy[k]);
      }
      break;
    case Kind::Ellipse:
      s += "ellipse " + pointText(t.ex, t.ey) + " " + numberText(t.ea) + " " + numberText(t.eb);
      break;
    case Kind::Group:
      s += "group " + t.groupName;
      break;
    }
  }
  return s;
}

} // namespace vbox
