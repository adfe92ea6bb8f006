//===- JsonDiagnosticRenderer.cpp - diagnostics as JSON for editors and CI -===//
#include "DiagnosticRenderer.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace vbox {

namespace {
nlohmann::json position(const SourceManager &sm, SourceLoc loc) {
  PresumedLoc p = sm.decode(loc);
  return {{"line", p.line}, {"column", p.column}};
}

nlohmann::json toJson(const Diagnostic &d, const SourceManager &sm) {
  nlohmann::json j;
  if (d.loc.isValid()) {
    PresumedLoc p = sm.decode(d.loc);
    j["file"] = std::string(p.file);
    j["line"] = p.line;
    j["column"] = p.column;
  }
  j["severity"] = severityName(d.severity);
  j["id"] = diagInfo(d.id).name;
  j["message"] = d.message;
  nlohmann::json ranges = nlohmann::json::array();
  for (const SourceRange &r : d.ranges)
    ranges.push_back({{"start", position(sm, r.begin)}, {"end", position(sm, r.end.isValid() ? r.end : r.begin)}});
  j["ranges"] = ranges;
  nlohmann::json fixits = nlohmann::json::array();
  for (const FixIt &f : d.fixIts)
    fixits.push_back({{"start", position(sm, f.range.begin)},
                      {"end", position(sm, f.range.end.isValid() ? f.range.end : f.range.begin)},
                      {"text", f.text}});
  j["fixits"] = fixits;
  nlohmann::json notes = nlohmann::json::array();
  for (const Diagnostic &n : d.notes) notes.push_back(toJson(n, sm));
  if (d.severity != Severity::Note) j["notes"] = notes;
  return j;
}
} // namespace

void renderJson(const DiagnosticsEngine &diags, const SourceManager &sm, std::ostream &os) {
  nlohmann::json doc;
  nlohmann::json list = nlohmann::json::array();
  for (const Diagnostic &d : diags.diagnostics()) list.push_back(toJson(d, sm));
  doc["diagnostics"] = list;
  doc["errors"] = diags.errorCount();
  doc["warnings"] = diags.warningCount();
  // Scripts may hold any bytes in comments; replace invalid UTF-8 rather than throw.
  os << doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

} // namespace vbox
