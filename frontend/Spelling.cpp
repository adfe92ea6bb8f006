//===- Spelling.cpp - matching words and suggesting spellings -------------===//
#include "Spelling.h"

#include <algorithm>

namespace vbox {

namespace {
char up(char c) { return (c >= 'a' && c <= 'z') ? char(c - 'a' + 'A') : c; }
} // namespace

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (up(a[i]) != up(b[i])) return false;
  return true;
}

bool isPrefixIgnoreCase(std::string_view word, std::string_view full) {
  return word.size() <= full.size() && equalsIgnoreCase(word, full.substr(0, word.size()));
}

std::string toUpper(std::string_view s) {
  std::string r(s);
  for (char &c : r) c = up(c);
  return r;
}

std::string toLower(std::string_view s) {
  std::string r(s);
  for (char &c : r)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return r;
}

size_t editDistance(std::string_view a, std::string_view b, size_t limit) {
  // Optimal string alignment: insertions, deletions, substitutions and
  // transpositions of neighbours (blakc -> black) each cost one.
  size_t la = a.size(), lb = b.size();
  if ((la > lb ? la - lb : lb - la) > limit) return limit + 1;
  std::vector<size_t> prev2(lb + 1), prev(lb + 1), cur(lb + 1);
  for (size_t j = 0; j <= lb; ++j) prev[j] = j;
  for (size_t i = 1; i <= la; ++i) {
    cur[0] = i;
    size_t rowMin = cur[0];
    for (size_t j = 1; j <= lb; ++j) {
      size_t sub = prev[j - 1] + (up(a[i - 1]) == up(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
      if (i > 1 && j > 1 && up(a[i - 1]) == up(b[j - 2]) && up(a[i - 2]) == up(b[j - 1]))
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      rowMin = std::min(rowMin, cur[j]);
    }
    if (rowMin > limit) return limit + 1;
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[lb];
}

std::string nearestSpelling(std::string_view word, const std::vector<std::string_view> &candidates) {
  if (word.empty() || word.size() > 64) return {};
  // A likely typo: one edit in a short word, up to a third of a longer one.
  size_t allowed = std::max<size_t>(1, word.size() / 3);
  size_t best = allowed + 1;
  std::string_view bestWord;
  for (std::string_view c : candidates) {
    size_t d = editDistance(word, c, allowed);
    if (d < best && d < word.size()) {
      best = d;
      bestWord = c;
    }
  }
  return std::string(bestWord);
}

std::string joinAlternatives(const std::vector<std::string> &items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += (i + 1 == items.size()) ? " or " : ", ";
    out += items[i];
  }
  return out;
}

} // namespace vbox
