//===- Spelling.h - case-insensitive prefix matching and nearest spellings -===//
// LANGUAGE.md §1: words match case-insensitively, by prefix; an ambiguous prefix
// lists its candidates; an unknown word gets the nearest valid spelling.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vbox {

bool equalsIgnoreCase(std::string_view a, std::string_view b);
/// True when `word` is a prefix of `full`, ignoring case.
bool isPrefixIgnoreCase(std::string_view word, std::string_view full);
std::string toUpper(std::string_view s);
std::string toLower(std::string_view s);
/// Edit distance with transpositions (optimal string alignment), case-insensitive; stops early above `limit` (returns limit+1).
size_t editDistance(std::string_view a, std::string_view b, size_t limit);
/// The candidate nearest to `word` by edit distance, when close enough to be a
/// likely typo (at most max(1, length/3) edits); empty otherwise.
std::string nearestSpelling(std::string_view word, const std::vector<std::string_view> &candidates);
/// "A, B or C"
std::string joinAlternatives(const std::vector<std::string> &items);

} // namespace vbox
