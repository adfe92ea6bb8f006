//===- Diagnostic.cpp - diagnostic table, builder, engine -----------------===//
#include "Diagnostic.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace vbox {

namespace {
const DiagInfo kDiagTable[] = {
#define DIAG(ID, SEVERITY, FORMAT) {#ID, Severity::SEVERITY, FORMAT},
#include "LexDiagnostics.def"
#include "ParseDiagnostics.def"
#include "CheckDiagnostics.def"
#include "../ir/CompileDiagnostics.def"
#undef DIAG
};
static_assert(sizeof(kDiagTable) / sizeof(kDiagTable[0]) == diag::NUM_DIAGNOSTICS);

std::string substitute(const char *format, const std::vector<std::string> &args) {
  std::string out;
  for (const char *p = format; *p; ++p) {
    if (*p == '%' && p[1] >= '0' && p[1] <= '9') {
      size_t i = size_t(p[1] - '0');
      if (i < args.size()) out += args[i];
      ++p;
    } else {
      out += *p;
    }
  }
  return out;
}
} // namespace

const char *severityName(Severity s) {
  switch (s) {
  case Severity::Note: return "note";
  case Severity::Warning: return "warning";
  case Severity::Error: return "error";
  }
  return "error";
}

const DiagInfo &diagInfo(diag::DiagId id) { return kDiagTable[id]; }

std::string formatNumber(double v, int maxDigits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string_view shortest(buf, size_t(res.ptr - buf));
  // Significant digits of the shortest form: past maxDigits they are binary noise of a
  // computed value (1.2000000000000002e-07), shown rounded instead.
  std::string_view mantissa = shortest.substr(0, shortest.find('e'));
  int digits = 0;
  bool leading = true;
  for (char c : mantissa)
    if (c >= '0' && c <= '9' && !(leading && c == '0')) ++digits, leading = false;
  if (digits > maxDigits) res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, maxDigits);
  std::string s(buf, res.ptr);
  // Keep a visible decimal point for integral values the way scripts write them.
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

DiagnosticBuilder::DiagnosticBuilder(DiagnosticsEngine &engine, SourceLoc loc, diag::DiagId id)
    : engine_(engine) {
  diag_.id = id;
  diag_.severity = diagInfo(id).severity;
  diag_.loc = loc;
}

DiagnosticBuilder::~DiagnosticBuilder() {
  diag_.message = substitute(diagInfo(diag_.id).format, args_);
  engine_.emit(std::move(diag_));
}

DiagnosticBuilder &DiagnosticBuilder::operator<<(std::string_view s) {
  args_.emplace_back(s);
  return *this;
}
DiagnosticBuilder &DiagnosticBuilder::operator<<(int64_t v) {
  args_.push_back(std::to_string(v));
  return *this;
}
DiagnosticBuilder &DiagnosticBuilder::operator<<(double v) {
  args_.push_back(formatNumber(v, kReadableDigits));
  return *this;
}
DiagnosticBuilder &DiagnosticBuilder::operator<<(SourceRange r) {
  if (r.isValid()) diag_.ranges.push_back(r);
  return *this;
}
DiagnosticBuilder &DiagnosticBuilder::operator<<(FixIt f) {
  diag_.fixIts.push_back(std::move(f));
  return *this;
}

void DiagnosticsEngine::emit(Diagnostic d) {
  if (d.severity == Severity::Note) {
    if (droppedLast_ || diags_.empty()) return;
    diags_.back().notes.push_back(std::move(d));
    return;
  }
  if (d.severity == Severity::Warning && warningsAsErrors_) d.severity = Severity::Error;
  if (limitReached_) {
    droppedLast_ = true;
    return;
  }
  droppedLast_ = false;
  if (d.severity == Severity::Error) {
    if (errorLimit_ != 0 && errors_ >= errorLimit_) {
      limitReached_ = true;
      droppedLast_ = true;
      Diagnostic stop;
      stop.id = diag::err_too_many_errors;
      stop.severity = Severity::Error;
      stop.loc = d.loc;
      stop.message = substitute(diagInfo(diag::err_too_many_errors).format, {std::to_string(errorLimit_)});
      diags_.push_back(std::move(stop));
      ++errors_;
      return;
    }
    ++errors_;
  } else {
    ++warnings_;
  }
  diags_.push_back(std::move(d));
}

void DiagnosticsEngine::sortByLocation() {
  // The "too many errors" marker stays last.
  auto end = diags_.end();
  if (limitReached_ && !diags_.empty()) --end;
  std::stable_sort(diags_.begin(), end, [](const Diagnostic &a, const Diagnostic &b) { return a.loc < b.loc; });
}

void DiagnosticsEngine::clear() {
  diags_.clear();
  errors_ = warnings_ = 0;
  limitReached_ = droppedLast_ = false;
}

} // namespace vbox
