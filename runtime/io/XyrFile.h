// EXP and LOAD files: ASCII "x y r [group]" lines (manual chapter 6 exp/load, LANGUAGE.md §3),
// written so that LOAD of an EXP file recreates exactly the same coordinates and radii.
#pragma once

#include "io/Frame.h"
#include "io/IoStatus.h"

#include <string>
#include <vector>

namespace vbox::io {

struct XyrRow {
  double x = 0, y = 0, r = 0; ///< m
  std::string group;          ///< "" when the line has no group
};

/// One line per particle of `selection` (indices; all particles when empty), in that order:
/// "x y r" or, with `withGroup`, "x y r group" (the group's name). Numbers in the shortest
/// form that reads back to the same double.
std::string formatXyr(const ParticleColumns &particles, std::span<const std::string> groupNames,
                      std::span<const std::uint32_t> selection, bool withGroup);
IoStatus writeXyr(const ParticleColumns &particles, std::span<const std::string> groupNames,
                  std::span<const std::uint32_t> selection, bool withGroup, const std::string &path);

/// Reads "x y r [group]" lines; blank lines and '#' comments are skipped, values may be
/// separated by spaces, tabs or commas. A line with another count of values, a value that is
/// not a number, or r <= 0 is an error naming the file and the line.
IoStatus parseXyr(const std::string &text, const std::string &path, std::vector<XyrRow> &rows);
IoStatus readXyr(const std::string &path, std::vector<XyrRow> &rows);

} // namespace vbox::io
