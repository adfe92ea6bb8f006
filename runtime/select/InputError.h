// InputError: a user-input error returned as a value by the scene commands (RANGE, GEN,
// GLINE, BALL, LOAD, EXP, BOX); LANGUAGE.md §9 "never a crash, never a silent guess".
#pragma once

#include "io/NumberText.h"

#include <string>

namespace vbox {

/// What went wrong, in words a script author can act on. The message carries no script
/// location: the caller (engine C ABI) prefixes the command's `file:line:col`. Messages about
/// a data file (LOAD) carry that file's own `path:line:col` because only the reader knows it.
struct InputError {
  std::string message;
};

/// A number as messages show it: the shortest text that reads back to it (0.03, 1e+300).
inline std::string numberText(double v) {
  std::string s;
  io::appendNumber(s, v);
  return s;
}

} // namespace vbox
