//===- Diagnostic.h - clang-style diagnostics: ids, builder, engine --------===//
// Every message the front end prints is a row of LexDiagnostics.def,
// ParseDiagnostics.def or CheckDiagnostics.def (STYLE.md §1). Emission is one
// streamed expression:  diags.report(loc, diag::err_x) << arg << range << FixIt::insert(..);
// The engine collects diagnostics (notes attach to the diagnostic before them),
// counts them and stops collecting after the error limit; renderers print them.
#pragma once

#include "SourceManager.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vbox {

namespace diag {
enum DiagId : uint16_t {
#define DIAG(ID, SEVERITY, FORMAT) ID,
#include "LexDiagnostics.def"
#include "ParseDiagnostics.def"
#include "CheckDiagnostics.def"
#include "../ir/CompileDiagnostics.def"
#undef DIAG
  NUM_DIAGNOSTICS
};
} // namespace diag

enum class Severity { Note, Warning, Error };
const char *severityName(Severity s);

struct DiagInfo {
  const char *name;   // "err_unknown_command"
  Severity severity;
  const char *format; // "%0" .. "%9" are the streamed arguments, in order
};
const DiagInfo &diagInfo(diag::DiagId id);

/// An edit that certainly fixes the error: replace `range` by `text`
/// (an empty range is an insertion, empty text a removal).
struct FixIt {
  SourceRange range;
  std::string text;
  static FixIt insert(SourceLoc at, std::string text) { return {{at, at}, std::move(text)}; }
  static FixIt replace(SourceRange r, std::string text) { return {r, std::move(text)}; }
  static FixIt remove(SourceRange r) { return {r, {}}; }
};

struct Diagnostic {
  diag::DiagId id{};
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::vector<SourceRange> ranges; // highlighted with ~ under the source line
  std::vector<FixIt> fixIts;
  std::string message;
  std::vector<Diagnostic> notes;
};

class DiagnosticsEngine;

/// Collects arguments, ranges and fix-its; emits into the engine when destroyed.
class DiagnosticBuilder {
public:
  DiagnosticBuilder(DiagnosticsEngine &engine, SourceLoc loc, diag::DiagId id);
  DiagnosticBuilder(const DiagnosticBuilder &) = delete;
  DiagnosticBuilder &operator=(const DiagnosticBuilder &) = delete;
  ~DiagnosticBuilder();

  DiagnosticBuilder &operator<<(std::string_view s);
  DiagnosticBuilder &operator<<(const std::string &s) { return *this << std::string_view(s); }
  DiagnosticBuilder &operator<<(const char *s) { return *this << std::string_view(s); }
  DiagnosticBuilder &operator<<(int64_t v);
  DiagnosticBuilder &operator<<(int v) { return *this << int64_t(v); }
  DiagnosticBuilder &operator<<(uint64_t v) { return *this << int64_t(v); }
  DiagnosticBuilder &operator<<(double v);
  DiagnosticBuilder &operator<<(SourceRange r);
  DiagnosticBuilder &operator<<(FixIt f);

private:
  DiagnosticsEngine &engine_;
  Diagnostic diag_;
  std::vector<std::string> args_;
};

/// Shortest decimal text that reads back as the same double ("5e-02" -> "0.05"), rounded to
/// `maxDigits` significant digits when it needs more.
std::string formatNumber(double v, int maxDigits = 17);
/// What messages show: 15 digits hide the noise of computed values (1.2e-07, not
/// 1.2000000000000002e-07) and keep every number a script can usefully write.
inline constexpr int kReadableDigits = 15;

class DiagnosticsEngine {
public:
  DiagnosticBuilder report(SourceLoc loc, diag::DiagId id) { return DiagnosticBuilder(*this, loc, id); }

  /// Stop collecting after this many errors (0: no limit); a final error says so.
  void setErrorLimit(unsigned limit) { errorLimit_ = limit; }
  void setWarningsAsErrors(bool on) { warningsAsErrors_ = on; }

  unsigned errorCount() const { return errors_; }
  unsigned warningCount() const { return warnings_; }
  bool hasErrors() const { return errors_ != 0; }
  const std::vector<Diagnostic> &diagnostics() const { return diags_; }
  /// Orders diagnostics by location (stable): a script reads top to bottom.
  void sortByLocation();
  void clear();

private:
  friend class DiagnosticBuilder;
  void emit(Diagnostic d);
  std::vector<Diagnostic> diags_;
  unsigned errors_ = 0, warnings_ = 0;
  unsigned errorLimit_ = 0;
  bool warningsAsErrors_ = false;
  bool limitReached_ = false;
  bool droppedLast_ = false; // notes of a dropped diagnostic are dropped too
};

} // namespace vbox
