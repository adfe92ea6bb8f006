//===- TextDiagnosticRenderer.cpp - clang-style text diagnostics ----------===//
#include "DiagnosticRenderer.h"

#include <algorithm>
#include <ostream>

namespace vbox {

namespace {
/// Display width of a code point: CJK and full-width forms take two columns.
unsigned widthOf(uint32_t cp) {
  if ((cp >= 0x1100 && cp <= 0x115F) || (cp >= 0x2E80 && cp <= 0xA4CF) || (cp >= 0xAC00 && cp <= 0xD7A3) ||
      (cp >= 0xF900 && cp <= 0xFAFF) || (cp >= 0xFE30 && cp <= 0xFE4F) || (cp >= 0xFF00 && cp <= 0xFF60) ||
      (cp >= 0xFFE0 && cp <= 0xFFE6))
    return 2;
  return 1;
}

/// The blank that keeps column `byte` of `line` aligned: tabs stay tabs.
std::string padTo(std::string_view line, size_t byte) {
  std::string pad;
  size_t i = 0;
  while (i < byte && i < line.size()) {
    unsigned char c = line[i];
    if (c == '\t') {
      pad += '\t';
      ++i;
      continue;
    }
    if (c < 0x80) {
      pad += ' ';
      ++i;
      continue;
    }
    uint32_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
    uint32_t cp = c & (0x7F >> len);
    for (uint32_t k = 1; k < len && i + k < line.size(); ++k) cp = (cp << 6) | (line[i + k] & 0x3F);
    pad.append(len == 1 ? 1 : widthOf(cp), ' ');
    i += len;
  }
  return pad;
}

void renderOne(const Diagnostic &d, const SourceManager &sm, std::ostream &os, bool showIds) {
  std::string id = showIds ? std::string(" [") + diagInfo(d.id).name + "]" : std::string();
  if (!d.loc.isValid()) {
    os << "vboxc: " << severityName(d.severity) << ": " << d.message << id << "\n";
    return;
  }
  PresumedLoc p = sm.decode(d.loc);
  os << p.file << ":" << p.line << ":" << p.column << ": " << severityName(d.severity) << ": " << d.message << id << "\n";
  std::string_view line = sm.lineText(d.loc);
  size_t lineStart = sm.offsetOf(d.loc) - (p.column - 1);
  FileId file = sm.fileOf(d.loc);
  os << line << "\n";
  // Marks: '~' under every highlighted range on this line, '^' at the location.
  std::string marks(line.size() + 1, ' ');
  for (const SourceRange &r : d.ranges) {
    if (!r.isValid() || sm.fileOf(r.begin) != file) continue;
    size_t from = sm.offsetOf(r.begin), to = r.end.isValid() ? sm.offsetOf(r.end) : from;
    for (size_t o = std::max(from, lineStart); o < std::min(to, lineStart + line.size()); ++o) marks[o - lineStart] = '~';
  }
  size_t caret = std::min<size_t>(p.column - 1, line.size());
  marks[caret] = '^';
  size_t last = marks.find_last_not_of(' ');
  std::string out;
  for (size_t i = 0; i <= last && i <= line.size();) {
    size_t len = 1;
    if (i < line.size()) {
      unsigned char c = line[i];
      len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
    }
    std::string blank = i < line.size() ? padTo(line.substr(i, len), len) : std::string(" ");
    if (marks[i] == ' ') out += blank;
    else out += std::string(1, marks[i]) + std::string(blank.size() - 1, '~');
    i += len;
  }
  os << out << "\n";
  for (const FixIt &f : d.fixIts) {
    if (!f.range.isValid() || sm.fileOf(f.range.begin) != file) continue;
    size_t at = sm.offsetOf(f.range.begin);
    if (at < lineStart || at > lineStart + line.size() || f.text.empty() || f.text == " ") continue;
    os << padTo(line, at - lineStart) << f.text << "\n";
  }
}
} // namespace

void renderText(const DiagnosticsEngine &diags, const SourceManager &sm, std::ostream &os, bool showIds) {
  for (const Diagnostic &d : diags.diagnostics()) {
    renderOne(d, sm, os, showIds);
    for (const Diagnostic &n : d.notes) renderOne(n, sm, os, showIds);
  }
}

void renderSummary(const DiagnosticsEngine &diags, std::ostream &os) {
  unsigned e = diags.errorCount(), w = diags.warningCount();
  if (e == 0 && w == 0) return;
  if (w) os << w << (w == 1 ? " warning" : " warnings");
  if (w && e) os << " and ";
  if (e) os << e << (e == 1 ? " error" : " errors");
  os << " generated.\n";
}

} // namespace vbox
