// NumberText: the shortest decimal text of a double that reads back as the same double
// (std::to_chars), used by EXP files and by messages; docs/generation.md "EXP".
#pragma once

#include <charconv>
#include <string>

namespace vbox {

/// Appends the shortest round-trip representation of v (e.g. 0.1 -> "0.1", 1e300 -> "1e+300").
inline void appendShortest(std::string& out, double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

inline std::string shortest(double v) {
  std::string s;
  appendShortest(s, v);
  return s;
}

} // namespace vbox
