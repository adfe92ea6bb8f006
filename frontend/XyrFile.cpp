//===- XyrFile.cpp - the LOAD particle file reader ------------------------===//
#include "XyrFile.h"

#include "Lexer.h"

namespace vbox {

XyrContents readXyrFile(const SourceManager &sm, FileId file, DiagnosticsEngine &diags, SourceRange loadedFrom) {
  static const char *kFieldNames[] = {"first (x)", "second (y)", "third (r)"};
  XyrContents out;
  std::string_view text = sm.bufferText(file);
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    // Fields and their offsets; a comment ends the line.
    std::vector<std::pair<std::string_view, size_t>> fields;
    size_t i = 0;
    while (i < line.size()) {
      char c = line[i];
      if (c == '#') break;
      if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
        ++i;
        continue;
      }
      size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != ',' &&
             line[i] != '#')
        ++i;
      fields.emplace_back(line.substr(start, i - start), start);
    }
    SourceLoc lineLoc = sm.locFor(file, uint32_t(pos));
    if (!fields.empty()) {
      if (fields.size() < 3 || fields.size() > 4) {
        SourceLoc at = lineLoc.advanced(uint32_t(fields.front().second));
        SourceRange whole(at, lineLoc.advanced(uint32_t(fields.back().second + fields.back().first.size())));
        diags.report(at, diag::err_xyr_fields) << int64_t(fields.size()) << whole;
        diags.report(loadedFrom.begin, diag::note_loaded_here) << loadedFrom;
        ++out.errors;
      } else {
        XyrParticle p;
        double *slots[] = {&p.x, &p.y, &p.r};
        bool ok = true;
        for (int f = 0; f < 3 && ok; ++f) {
          if (!Lexer::parseNumber(fields[f].first, *slots[f])) {
            SourceLoc at = lineLoc.advanced(uint32_t(fields[f].second));
            diags.report(at, diag::err_xyr_number)
                << fields[f].first << kFieldNames[f] << SourceRange(at, at.advanced(uint32_t(fields[f].first.size())));
            ok = false;
          }
        }
        if (ok && !(p.r > 0)) {
          SourceLoc at = lineLoc.advanced(uint32_t(fields[2].second));
          diags.report(at, diag::err_xyr_radius) << fields[2].first
                                                 << SourceRange(at, at.advanced(uint32_t(fields[2].first.size())));
          ok = false;
        }
        if (ok) {
          if (fields.size() == 4) p.group = std::string(fields[3].first);
          out.particles.push_back(std::move(p));
        } else {
          ++out.errors;
          diags.report(loadedFrom.begin, diag::note_loaded_here) << loadedFrom;
        }
      }
    }
    pos = end + 1;
  }
  return out;
}

} // namespace vbox
