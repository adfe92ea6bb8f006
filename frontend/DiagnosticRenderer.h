//===- DiagnosticRenderer.h - print diagnostics as text or JSON -----------===//
// Text is clang's: `file:line:col: error: message`, the source line, a caret
// under the token with ~ under its range, then the fix-it text. JSON is one
// document for editors and CI: {"diagnostics": [...], "errors": n, "warnings": n}.
#pragma once

#include "Diagnostic.h"

#include <iosfwd>

namespace vbox {

/// With `showIds`, each message ends with its id, `[err_unknown_command]` (tests, docs).
void renderText(const DiagnosticsEngine &diags, const SourceManager &sm, std::ostream &os, bool showIds = false);
/// Prints "N errors and M warnings generated." when there are any.
void renderSummary(const DiagnosticsEngine &diags, std::ostream &os);
void renderJson(const DiagnosticsEngine &diags, const SourceManager &sm, std::ostream &os);

} // namespace vbox
