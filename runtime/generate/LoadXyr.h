// LoadXyr: LOAD, particles from an ASCII `x y r [group]` file, scaled and windowed
// (LANGUAGE.md §3 LOAD; file rules in docs/generation.md "LOAD").
//
// File rules:
//   - One particle per line: x, y, r as decimal numbers (C syntax, optional exponent and
//     leading +), then optionally a group name. Spaces, tabs and commas separate fields;
//     CR LF line ends and a leading UTF-8 byte-order mark are accepted.
//   - `#`, `!` or `;` starts a comment to the end of the line (as in scripts); blank and
//     comment-only lines are skipped. Nothing else is skipped.
//   - Errors, each with the file's `path:line:col`: a field that is not a number, a number
//     out of double range, NaN or Inf, r <= 0, fewer than 3 or more than 4 fields, a group
//     name with a control or non-ASCII byte. All errors are collected (up to kMaxLoadErrors)
//     and no particle is created when there is one.
//   - scale multiplies x, y and r; the x/y window then keeps the particles whose scaled
//     centre is in [lo, hi), the same half-open rule as RANGE.
//   - Group names compare case-insensitively (LANGUAGE.md §1), keeping the first spelling.
#pragma once

#include "select/InputError.h"
#include "select/Selector.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vbox {

struct LoadRequest {
  double scale = 1.0;
  std::optional<Interval> x, y; // window on scaled centres
};

/// Particles as read: centres, radii, and per particle an index into groupNames (kNoGroup
/// for a line without a group).
struct XyrParticles {
  std::vector<double> x, y, r;
  std::vector<std::int32_t> group;
  std::vector<std::string> groupNames;
};

inline constexpr std::size_t kMaxLoadErrors = 20;

struct LoadResult {
  XyrParticles particles;         // empty when there are errors
  std::vector<InputError> errors; // data errors, or one I/O error
  bool ioFailure = false;         // the file could not be read (exit code 4 upstream)
  std::size_t outsideWindow = 0;  // valid lines left out by the x/y window
};

/// Checks scale > 0 and finite, and the window intervals.
std::optional<InputError> validateLoad(const LoadRequest& request);

/// Parses file content; `fileName` is used in the error locations.
LoadResult parseXyr(std::string_view text, const std::string& fileName,
                    const LoadRequest& request);

/// Reads and parses the file at `path`.
LoadResult loadXyr(const std::string& path, const LoadRequest& request);

} // namespace vbox
