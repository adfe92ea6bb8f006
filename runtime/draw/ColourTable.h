// The ten layer colours (LANGUAGE.md §7, manual chapter 8 ColorRicebal.txt) and --colormap files.
#pragma once

#include "io/IoStatus.h"

#include <array>
#include <string>

namespace vbox::draw {

struct Rgb {
  double r = 0, g = 0, b = 0; ///< 0..1
};

/// Colour number 0-9 -> RGB.
using ColourTable = std::array<Rgb, 10>;

/// The manual's default table (ColorRicebal.txt): lg green yellow red white black mg blue gb violet.
ColourTable defaultColourTable();

/// Parses a colormap text: ten lines of "r g b" with values in [0, 1]; blank lines and lines
/// starting with '#' are skipped. Errors name the file and the line.
io::IoStatus parseColourTable(const std::string &text, const std::string &path, ColourTable &out);

/// Finds a --colormap file as vbox2jpg does: a name with a '/' is used as given; a bare name is
/// looked up in the current directory, then in `dataDir`, then in $HOME. Returns the path found,
/// or the name itself when none exists (the read then reports it).
std::string findColourMapFile(const std::string &name, const std::string &dataDir);

/// findColourMapFile + read + parseColourTable.
io::IoStatus loadColourTable(const std::string &name, const std::string &dataDir, ColourTable &out);

} // namespace vbox::draw
