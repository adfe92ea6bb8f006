// Exact text form of numbers for the ASCII outputs: shortest round-trip printing and strict parsing.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace vbox::io {

/// Appends the shortest decimal text that reads back to exactly `v` (std::to_chars).
inline void appendNumber(std::string &out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

inline void appendNumber(std::string &out, std::uint64_t v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

/// Parses the whole of `text` as a number; false on anything else.
template <typename T> bool parseNumber(std::string_view text, T &value) {
  if (!text.empty() && text.front() == '+')
    text.remove_prefix(1);
  auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

} // namespace vbox::io
