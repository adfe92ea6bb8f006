//===- Main.cpp - the vboxc driver: options, actions, exit codes ----------===//
// One pipeline, run as far as the chosen Action (MLIR Toy's `-emit=` driver):
//   tokens -> ast -> check
// Each later stage (scene, llvm, object, run) is one more enumerator after
// Check and one more step in runPipeline(); the options that select them go in
// addActionOptions(). Exit codes (TEAM.md): 0 clean, 1 script errors, 2 usage.
#include "Ast.h"
#include "Checker.h"
#include "DiagnosticRenderer.h"
#include "Lexer.h"
#include "Parser.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace {

/// How far to run the pipeline, in pipeline order.
enum class Action { Tokens, Ast, Check };

enum ExitCode { ExitClean = 0, ExitScriptErrors = 1, ExitUsage = 2 };

struct DriverOptions {
  std::vector<std::string> inputs;
  bool check = false;
  std::string emit;
  std::string diagnosticsFormat = "text";
  unsigned errorLimit = 100;
  bool warningsAsErrors = false;
  bool showDiagnosticIds = false;
};

void addActionOptions(CLI::App &app, DriverOptions &o) {
  app.add_flag("--check", o.check, "Check the scripts (syntax, meaning, time step) and report every problem");
  app.add_option("--emit", o.emit, "Stop after a stage and print it: tokens or ast")
      ->check(CLI::IsMember({"tokens", "ast"}));
}

void printTokens(const vbox::SourceManager &sm, vbox::FileId file, vbox::DiagnosticsEngine &diags) {
  vbox::Lexer lexer(sm, file, diags);
  for (const vbox::Token &t : lexer.lexAll()) {
    vbox::PresumedLoc p = sm.decode(t.loc);
    std::cout << p.line << ":" << p.column << " " << vbox::tokenKindName(t.kind);
    if (t.is(vbox::TokenKind::Number)) std::cout << " " << vbox::formatNumber(t.number);
    if (!t.isEndOfCommand()) std::cout << " '" << t.text << "'";
    std::cout << "\n";
  }
}

int runPipeline(Action action, const DriverOptions &o) {
  vbox::SourceManager sm;
  vbox::DiagnosticsEngine diags;
  diags.setErrorLimit(o.errorLimit);
  diags.setWarningsAsErrors(o.warningsAsErrors);
  for (const std::string &path : o.inputs) {
    std::string why;
    std::optional<vbox::FileId> file = sm.addFile(path, &why);
    if (!file) {
      diags.report(vbox::SourceLoc(), vbox::diag::err_cannot_read_script) << path << why;
      continue;
    }
    if (action == Action::Tokens) {
      printTokens(sm, *file, diags);
      continue;
    }
    vbox::Program program = vbox::parseBuffer(sm, *file, diags);
    if (action == Action::Ast) {
      vbox::dumpAst(program, sm, std::cout);
      continue;
    }
    vbox::checkProgram(std::move(program), sm, diags);
  }
  diags.sortByLocation();
  if (o.diagnosticsFormat == "json") {
    vbox::renderJson(diags, sm, std::cout);
  } else {
    vbox::renderText(diags, sm, std::cerr, o.showDiagnosticIds);
    vbox::renderSummary(diags, std::cerr);
  }
  return diags.hasErrors() ? ExitScriptErrors : ExitClean;
}

} // namespace

int main(int argc, char **argv) {
  CLI::App app{"vboxc: the compiler for VBOX 2D discrete-element scripts (VBOX 1.4)", "vboxc"};
  app.set_version_flag("--version", std::string("vboxc ") + VBOXC_VERSION + " (VBOX 1.4 scripts)");
  DriverOptions o;
  app.add_option("scripts", o.inputs, "VBOX scripts (push.py ...)")->required();
  addActionOptions(app, o);
  app.add_option("--diagnostics-format", o.diagnosticsFormat, "text (clang style, on stderr) or json (on stdout)")
      ->check(CLI::IsMember({"text", "json"}));
  app.add_option("--error-limit", o.errorLimit, "Stop after this many errors (0: no limit)")->capture_default_str();
  app.add_flag("--Werror", o.warningsAsErrors, "Treat warnings as errors");
  app.add_flag("--diagnostic-ids", o.showDiagnosticIds, "End each message with its id, [err_unknown_command]");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return app.exit(e) == 0 ? ExitClean : ExitUsage;
  }
  if (o.check && !o.emit.empty()) {
    std::cerr << "vboxc: error: --check and --emit choose different actions; give one\n";
    return ExitUsage;
  }
  Action action;
  if (o.emit == "tokens") action = Action::Tokens;
  else if (o.emit == "ast") action = Action::Ast;
  else if (o.check) action = Action::Check;
  else {
    std::cerr << "vboxc: error: no action given; use --check (or --emit=tokens|ast)\n";
    return ExitUsage;
  }
  return runPipeline(action, o);
}
