// EXP writing and LOAD reading of "x y r [group]" files (XyrFile.h).
#include "io/XyrFile.h"

#include "io/AtomicFile.h"
#include "io/NumberText.h"
#include "io/TextFields.h"

namespace vbox::io {

std::string formatXyr(const ParticleColumns &p, std::span<const std::string> groupNames,
                      std::span<const std::uint32_t> selection, bool withGroup) {
  std::string out;
  const size_t n = selection.empty() ? p.size() : selection.size();
  out.reserve(n * 64);
  for (size_t k = 0; k < n; ++k) {
    size_t i = selection.empty() ? k : selection[k];
    appendNumber(out, p.x[i]);
    out += ' ';
    appendNumber(out, p.y[i]);
    out += ' ';
    appendNumber(out, p.radius[i]);
    if (withGroup) {
      std::int32_t g = p.group[i];
      out += ' ';
      out += g >= 0 && static_cast<size_t>(g) < groupNames.size() && !groupNames[g].empty() ? groupNames[g]
                                                                                            : std::string("-");
    }
    out += '\n';
  }
  return out;
}

IoStatus writeXyr(const ParticleColumns &p, std::span<const std::string> groupNames,
                  std::span<const std::uint32_t> selection, bool withGroup, const std::string &path) {
  return writeFileAtomically(path, formatXyr(p, groupNames, selection, withGroup));
}

IoStatus parseXyr(const std::string &text, const std::string &path, std::vector<XyrRow> &rows) {
  rows.clear();
  size_t pos = 0, lineNo = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos)
      end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    std::vector<std::string_view> words = splitFields(line, " \t\r,");
    if (words.empty())
      continue;
    auto bad = [&](const std::string &what) {
      return IoStatus::failure(path, "line " + std::to_string(lineNo) + ": " + what);
    };
    if (words.size() != 3 && words.size() != 4)
      return bad("expected 'x y r' or 'x y r group', found " + std::to_string(words.size()) + " values");
    XyrRow row;
    double *fields[3] = {&row.x, &row.y, &row.r};
    for (int c = 0; c < 3; ++c)
      if (!parseNumber(words[c], *fields[c]))
        return bad("'" + std::string(words[c]) + "' is not a number");
    if (!(row.r > 0))
      return bad("radius " + std::string(words[2]) + " is not positive");
    if (words.size() == 4 && words[3] != "-")
      row.group = std::string(words[3]);
    rows.push_back(std::move(row));
  }
  return IoStatus::success();
}

IoStatus readXyr(const std::string &path, std::vector<XyrRow> &rows) {
  std::string text;
  if (IoStatus s = readWholeFile(path, text); !s.ok())
    return s;
  return parseXyr(text, path, rows);
}

} // namespace vbox::io
