// InputError: a user-input error returned as a value by the scene commands (RANGE, GEN,
// GLINE, BALL, LOAD, EXP, BOX); LANGUAGE.md §9 "never a crash, never a silent guess".
#pragma once

#include "io/NumberText.h"

#include <string>
#include <utility>

namespace vbox {

/// What went wrong, in words a script author can act on. Printed clang-style as
/// `<location>: error: <message>`, where location is the error's own when set (a LOAD data
/// file's `path:line:col`, known only to the reader) and otherwise the script command's,
/// which the caller (engine C ABI) knows.
struct InputError {
  explicit InputError(std::string what, std::string where = {})
      : message(std::move(what)), location(std::move(where)) {}

  std::string message;
  std::string location; // empty: the location of the command being run
};

/// A number as messages show it: the shortest text that reads back to it (0.03, 1e+300).
inline std::string numberText(double v) {
  std::string s;
  io::appendNumber(s, v);
  return s;
}

} // namespace vbox
