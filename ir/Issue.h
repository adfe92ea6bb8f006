// Issue: a problem a Scene IR pass or the verifier reports, at the script line of the op.
// The driver renders it as a clang-style diagnostic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vbox::ir {

struct Issue {
  enum Severity { Error, Warning, Note } severity = Error;
  std::uint32_t line = 0, column = 0;
  std::string message;
};

inline bool hasErrors(const std::vector<Issue> &issues) {
  for (const Issue &issue : issues)
    if (issue.severity == Issue::Error)
      return true;
  return false;
}

} // namespace vbox::ir
