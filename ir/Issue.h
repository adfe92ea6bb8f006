// Issue: a problem a Scene IR pass or the verifier reports, at the script line of the op.
// The driver renders it as a clang-style diagnostic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vbox::ir {

/// Where an op came from in the script (1-based line and column, 0 when built by hand), and
/// the front end's raw SourceLoc of its command (0: none), so drivers can show the line.
struct Location {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::uint32_t source = 0;
};

struct Issue {
  enum Severity { Error, Warning, Note } severity = Error;
  Location loc;
  std::string message;
};

inline bool hasErrors(const std::vector<Issue> &issues) {
  for (const Issue &issue : issues)
    if (issue.severity == Issue::Error)
      return true;
  return false;
}

} // namespace vbox::ir
