// ExportXyr: EXP, the `x y r [group]` file of the particles in range (LANGUAGE.md §3 EXP;
// docs/generation.md "EXP").
//
// Each number is written in its shortest round-trip form (std::to_chars), so LOAD of the file
// gives back exactly the same doubles. With GROUP, a particle in a group gets its group name
// as a fourth field and a particle in no group gets none (LOAD reads that back as no group).
// No header line: other DEM software reads the file too. The file is written under a
// temporary name and renamed, so a killed run never leaves half a file.
#pragma once

#include "io/IoStatus.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace vbox {

/// Read-only view of the particle arrays EXP needs.
struct XyrView {
  std::span<const double> x, y, r;
  std::span<const std::int32_t> group;        // index into groupNames, or kNoGroup
  std::span<const std::string> groupNames;
};

/// The file content for the particles `indices` (in that order).
std::string formatXyr(const XyrView& particles, std::span<const std::size_t> indices,
                      bool withGroup);

/// Writes formatXyr(...) to `path` atomically; failures carry the path (exit code 4).
io::IoStatus exportXyr(const std::string& path, const XyrView& particles,
                       std::span<const std::size_t> indices, bool withGroup);

} // namespace vbox
