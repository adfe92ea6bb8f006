// PRINT output: the ASCII particle file data/all_<step>.dat and its reader (docs/formats.md,
// LANGUAGE.md §4 SET PRINT); vboxplot draws from it.
#pragma once

#include "io/Frame.h"
#include "io/IoStatus.h"

#include <string>

namespace vbox::io {

/// The format version written in the first line; readers reject a newer one.
inline constexpr int kDatFormatVersion = 1;

/// "<dir>/all_<step, 10 digits>.dat".
std::string datFileName(const std::string &dir, std::uint64_t step);

/// The text of a frame in the all_*.dat format: a header of '#' lines (step, time, group names,
/// walls, bonds, column names), then one particle per line. Doubles are printed in the shortest
/// form that reads back to the same bits, so the same frame gives the same bytes.
std::string formatDat(const Frame &frame);

/// formatDat() written atomically to `path`.
IoStatus writeDat(const Frame &frame, const std::string &path);

/// Reads a file written by writeDat (or by hand: any column order named by the "# columns"
/// line; id, x, y, r are required). Errors name the file, the line and what is wrong.
IoStatus readDat(const std::string &path, FrameData &out);
/// The same, from text already in memory; `path` is used for messages only.
IoStatus parseDat(const std::string &text, const std::string &path, FrameData &out);

} // namespace vbox::io
