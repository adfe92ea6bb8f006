// Splitting a line of the ASCII formats (all_*.dat, x y r files, colormaps) into its fields.
#pragma once

#include <string_view>
#include <vector>

namespace vbox::io {

/// The non-empty runs of `line` between characters of `separators`.
inline std::vector<std::string_view> splitFields(std::string_view line, std::string_view separators = " \t\r") {
  std::vector<std::string_view> fields;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && separators.find(line[i]) != std::string_view::npos)
      ++i;
    size_t start = i;
    while (i < line.size() && separators.find(line[i]) == std::string_view::npos)
      ++i;
    if (i > start)
      fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

} // namespace vbox::io
