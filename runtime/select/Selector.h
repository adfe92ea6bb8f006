// Selector: the RANGE clause shared by PROP, BOND, FIX, FREE, INI, DEL and EXP
// (LANGUAGE.md §6; boundary rules in docs/generation.md "Range selection").
//
// A Selector is a list of terms joined by AND/OR and evaluated strictly left to right
// (`a OR b AND c` means `(a OR b) AND c`, as the manual's examples read). A term tests a
// particle's centre and group:
//   - Box:     X interval, Y interval, or both (a rectangle). Intervals are half-open
//              [lo, hi), so adjacent ranges `y 0 500` and `y 500 1000` partition the line and
//              a particle exactly at y = 500 belongs to the second one only.
//   - Quad:    P4, four vertices given counter-clockwise; a simple polygon (convex or not).
//              The same half-open rule, generalised: points on the left/bottom edges are
//              inside, on the right/top edges outside, so quads sharing an edge never both
//              claim a point on it.
//   - Ellipse: (x-x0)²/a² + (y-y0)²/b² <= 1, closed as LANGUAGE.md §6 states.
//   - Group:   the particle's group index equals the named group's.
// An empty selector (no RANGE clause) selects every particle.
//
// Building validates each term and returns an InputError value (clockwise or self-
// intersecting P4, min >= max, a <= 0, non-finite numbers); nothing is flipped or guessed.
// Group terms hold a name until resolveGroups() binds them to the group table.
#pragma once

#include "select/InputError.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vbox {

/// Half-open interval [lo, hi) of one coordinate, metres.
struct Interval {
  double lo;
  double hi;
};

/// How a term combines with everything to its left.
enum class Join : std::uint8_t { And, Or };

/// Group index meaning "not yet resolved" (Group terms) or "in no group" (particles).
inline constexpr std::int32_t kNoGroup = -1;

class Selector {
public:
  enum class Kind : std::uint8_t { Box, Quad, Ellipse, Group };

  struct Term {
    Kind kind = Kind::Box;
    Join join = Join::And; // with the terms to the left; ignored for the first term
    // Box
    bool hasX = false, hasY = false;
    Interval x{0, 0}, y{0, 0};
    // Quad: vertices counter-clockwise
    double qx[4] = {}, qy[4] = {};
    // Ellipse
    double ex = 0, ey = 0, ea = 0, eb = 0;
    // Group
    std::string groupName;
    std::int32_t groupIndex = kNoGroup;
  };

  /// X and/or Y interval (at least one). Errors: none given, lo >= hi, non-finite bound.
  std::optional<InputError> addBox(std::optional<Interval> x, std::optional<Interval> y,
                                   Join join = Join::And);
  /// P4 with vertices (x[i], y[i]) in the order written. Errors: see validateQuad.
  std::optional<InputError> addQuad(const double (&x)[4], const double (&y)[4],
                                    Join join = Join::And);
  /// ELLIPSE (x0 y0) a b. Errors: a <= 0, b <= 0, non-finite values.
  std::optional<InputError> addEllipse(double x0, double y0, double a, double b,
                                       Join join = Join::And);
  /// GROUP name; bound to an index by resolveGroups().
  std::optional<InputError> addGroup(std::string name, Join join = Join::And);

  /// Binds every Group term to its index in `groupNames` (compared case-insensitively,
  /// LANGUAGE.md §1). Error: a name that is not in the table ("never assigned").
  std::optional<InputError> resolveGroups(std::span<const std::string> groupNames);

  bool empty() const { return terms_.empty(); }
  std::span<const Term> terms() const { return terms_; }

  /// Is a particle with centre (x, y) in group `group` selected? Group terms must be resolved.
  bool contains(double x, double y, std::int32_t group) const;

  /// Indices i (ascending) of the particles selected, over parallel arrays of centres and
  /// group indices; `out` is cleared first.
  void select(std::span<const double> x, std::span<const double> y,
              std::span<const std::int32_t> group, std::vector<std::size_t>& out) const;

  /// The selector in script-like words with the boundary rule shown, e.g.
  /// `y [0, 500) and group sed`; "all" when empty. For --emit-scene and messages.
  std::string str() const;

private:
  std::vector<Term> terms_;
};

/// Do two group names name the same group? ASCII case-insensitive (LANGUAGE.md §1).
bool sameGroupName(std::string_view a, std::string_view b);

/// Checks a P4 quadrilateral: every coordinate finite, not self-intersecting (opposite edges
/// neither cross nor touch), positive signed area (counter-clockwise). Collinear consecutive
/// vertices are allowed (the manual's palaeohigh P4 is a triangle written with four points).
std::optional<InputError> validateQuad(const double (&x)[4], const double (&y)[4]);

/// Checks a coordinate interval: both bounds finite and lo < hi.
std::optional<InputError> validateInterval(const char* axis, Interval v);

} // namespace vbox
