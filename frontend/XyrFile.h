//===- XyrFile.h - read the `x y r [group]` particle files of LOAD --------===//
// LANGUAGE.md §3 LOAD and the manual's `init_xyr.dat` (written by EXP): one
// particle per line, fields separated by blanks or commas, blank lines and `#`
// comments ignored: the same rules as runtime/io's parseXyr, which reads the file
// at run time, so what the checker accepts the run accepts. Errors point into the
// data file itself, every bad line at its own line and column.
#pragma once

#include "Diagnostic.h"

#include <string>
#include <vector>

namespace vbox {

struct XyrParticle {
  double x = 0, y = 0, r = 0; // m
  std::string group;          // empty when the line has three fields
};

struct XyrContents {
  std::vector<XyrParticle> particles;
  unsigned errors = 0;
};

/// Reads buffer `file`, reporting each bad line at its own file:line:col, with a
/// note pointing at `loadedFrom` (the file name in the LOAD command).
XyrContents readXyrFile(const SourceManager &sm, FileId file, DiagnosticsEngine &diags, SourceRange loadedFrom);

} // namespace vbox
