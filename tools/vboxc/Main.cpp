//===- Main.cpp - the vboxc driver: options, actions, exit codes ----------===//
// One pipeline, run as far as the chosen Action (MLIR Toy's `-emit=` driver):
//   tokens -> ast -> check -> scene -> llvm -> executable | run
// Each stage is one enumerator and one step in runPipeline(); the options that
// select them go in addActionOptions(). The stages after the checker are
// codegen/Pipeline.h. Exit codes (TEAM.md): 0 clean, 1 script errors, 2 usage;
// --run returns the scene program's own exit code.
#include "Ast.h"
#include "Checker.h"
#include "DiagnosticRenderer.h"
#include "Lexer.h"
#include "Parser.h"
#include "codegen/Pipeline.h"
#include "ir/BuildScene.h"
#include "ir/Printer.h"
#include "study/TimeStepStudy.h"
#include "JobScript.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace {

/// How far to run the pipeline, in pipeline order.
enum class Action { Tokens, Ast, Check, Scene, Llvm, Executable, Run };

enum ExitCode { ExitClean = 0, ExitScriptErrors = 1, ExitUsage = 2 };

struct DriverOptions {
  std::vector<std::string> inputs;
  bool check = false;
  std::string emit;
  std::string diagnosticsFormat = "text";
  unsigned errorLimit = 100;
  bool warningsAsErrors = false;
  bool showDiagnosticIds = false;
  // code generation
  bool emitScene = false, emitIr = false, run = false, noSpecialize = false;
  std::string output;    // -o
  std::string optLevel = "3";
  std::string targetCpu; // --target-cpu
  std::vector<std::string> programArgs; // after `--`, for --run
  vbox::study::StudyOptions study;      // --study dt (tools/study)
  // --emit-job (tools/jobs): a cluster job script for a script that checks clean
  std::string emitJob, jobName, sweep;
  unsigned cores = 0;
};

void addActionOptions(CLI::App &app, DriverOptions &o) {
  app.add_flag("--check", o.check, "Check the scripts (syntax, meaning, time step) and report every problem");
  app.add_option("--emit", o.emit, "Stop after a stage and print it: tokens, ast, scene or ir")
      ->check(CLI::IsMember({"tokens", "ast", "scene", "ir"}));
  app.add_flag("--emit-scene", o.emitScene, "Print the Scene IR with its analyses (same as --emit=scene)");
  app.add_flag("--emit-ir", o.emitIr, "Print the optimised LLVM IR (-O0: unoptimised; same as --emit=ir)");
  app.add_option("-o", o.output, "Compile to a standalone executable")->type_name("FILE");
  app.add_flag("--run", o.run, "Compile in-process (JIT) and run; program options follow `--`");
  app.add_option("-O", o.optLevel, "Optimisation level: 3 (default) or 0")
      ->check(CLI::IsMember({"0", "3"}));
  app.add_flag("--no-specialize", o.noSpecialize, "Run every phase on the runtime's generic reference kernels");
  app.add_option("--target-cpu", o.targetCpu, "CPU to generate code for (default: this machine's)")
      ->type_name("CPU");
  vbox::study::addStudyOptions(app, o.study);
  app.add_option("--emit-job", o.emitJob, "Check the script, then write a cluster job script beside it")
      ->type_name("lsf|sge|pbs|slurm");
  app.add_option("--cores", o.cores, "--emit-job: threads to ask the scheduler for (default: the manual's)");
  app.add_option("--name", o.jobName, "--emit-job: the job's name (default: the script's name)");
  app.add_option("--sweep", o.sweep, "--emit-job: a job array, one variant per value: 'PROP fric 0.0,0.3,0.6'");
}

int runPipeline(Action action, const DriverOptions &o);

/// --emit-job: the script must check clean first (a job that fails on the cluster costs a queue wait).
int emitJobScript(const DriverOptions &o) {
  vbox::jobs::JobRequest request;
  if (!vbox::jobs::parseScheduler(o.emitJob, request.scheduler)) {
    std::cerr << "vboxc: error: --emit-job takes lsf, sge, pbs or slurm, not '" << o.emitJob << "'\n";
    return ExitUsage;
  }
  std::string error;
  if (!o.sweep.empty() && !vbox::jobs::parseSweep(o.sweep, request.sweep, error)) {
    std::cerr << "vboxc: error: --sweep: " << error << "\n";
    return ExitUsage;
  }
  request.sweepEnabled = !o.sweep.empty();
  request.scriptPath = o.inputs.front();
  request.cores = o.cores;
  request.name = o.jobName;
  if (const int checked = runPipeline(Action::Check, o); checked != ExitClean)
    return checked;
  return vbox::jobs::emitJob(request);
}

/// IR-pass and lowering problems as diagnostics at their commands.
void reportIssues(const std::vector<vbox::ir::Issue> &issues, vbox::DiagnosticsEngine &diags) {
  for (const vbox::ir::Issue &issue : issues)
    diags.report(vbox::SourceLoc::fromRaw(issue.loc.source),
                 issue.severity == vbox::ir::Issue::Error ? vbox::diag::err_scene_compile
                                                           : vbox::diag::warn_scene_compile)
        << issue.message;
}

/// The stages after the checker for one script; returns the exit code of --run, else -1.
int compileScript(Action action, const DriverOptions &o, vbox::CheckedProgram &checked,
                  const vbox::SourceManager &sm, const std::string &path,
                  vbox::DiagnosticsEngine &diags, std::function<void()> flushDiagnostics) {
  vbox::ir::Scene scene = vbox::ir::buildScene(checked, sm, path);
  std::vector<vbox::ir::Issue> issues;
  const bool analysed = vbox::codegen::runScenePasses(scene, issues);
  reportIssues(issues, diags);
  if (!analysed)
    return -1;
  if (o.study.active()) {
    issues.clear();
    const int status = vbox::study::runStudy(scene, o.study, issues);
    reportIssues(issues, diags);
    return status;
  }
  if (action == Action::Scene) {
    std::cout << vbox::ir::printScene(scene);
    return -1;
  }
  vbox::codegen::CompileOptions options;
  options.specialise = !o.noSpecialize;
  options.level = o.optLevel == "0" ? vbox::codegen::OptLevel::O0 : vbox::codegen::OptLevel::O3;
  options.targetCpu = o.targetCpu;
  issues.clear();
  auto compiled = vbox::codegen::compileScene(scene, options, issues);
  reportIssues(issues, diags);
  if (!compiled) {
    diags.report(vbox::SourceLoc(), vbox::diag::err_codegen_internal) << llvm::toString(compiled.takeError());
    return -1;
  }
  if (!*compiled)
    return -1;
  switch (action) {
  case Action::Llvm:
    std::cout << vbox::codegen::moduleText(**compiled);
    return -1;
  case Action::Executable:
    if (llvm::Error error = vbox::codegen::writeExecutable(**compiled, o.output))
      diags.report(vbox::SourceLoc(), vbox::diag::err_program_build) << llvm::toString(std::move(error));
    return -1;
  default: {
    flushDiagnostics();
    auto status = vbox::codegen::runInProcess(std::move(*compiled), path, o.programArgs);
    if (!status) {
      diags.report(vbox::SourceLoc(), vbox::diag::err_jit_run) << llvm::toString(status.takeError());
      return -1;
    }
    return *status;
  }
  }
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
  int runStatus = -1;
  bool flushed = false;
  // Diagnostics print once: before a --run program starts, else at the end.
  auto flush = [&] {
    if (flushed)
      return;
    flushed = true;
    diags.sortByLocation();
    if (o.diagnosticsFormat == "json") {
      vbox::renderJson(diags, sm, std::cout);
    } else {
      vbox::renderText(diags, sm, std::cerr, o.showDiagnosticIds);
      vbox::renderSummary(diags, std::cerr);
    }
  };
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
    vbox::CheckedProgram checked = vbox::checkProgram(std::move(program), sm, diags);
    if (action > Action::Check && checked.ok && !diags.hasErrors())
      runStatus = compileScript(action, o, checked, sm, path, diags, flush);
  }
  flush();
  if (diags.hasErrors())
    return ExitScriptErrors;
  return runStatus >= 0 ? runStatus : ExitClean;
}

} // namespace

int main(int argc, char **argv) {
  CLI::App app{"vboxc: the compiler for VBOX 2D discrete-element scripts (VBOX 1.4)", "vboxc"};
  app.set_version_flag("--version", std::string("vboxc ") + VBOXC_VERSION + " (VBOX 1.4 scripts)");
  DriverOptions o;
  // Everything after `--` belongs to the scene program that --run starts.
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--") {
      o.programArgs.assign(argv + i + 1, argv + argc);
      argc = i;
      break;
    }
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
  if (o.emitScene) o.emit = o.emit.empty() ? "scene" : o.emit + ",";
  if (o.emitIr) o.emit = o.emit.empty() ? "ir" : o.emit + ",";
  const int chosen = (o.check ? 1 : 0) + (o.emit.empty() ? 0 : 1) + (o.output.empty() ? 0 : 1) + (o.run ? 1 : 0) + (o.study.active() ? 1 : 0) + (o.emitJob.empty() ? 0 : 1);
  if (chosen > 1 || o.emit.find(',') != std::string::npos) {
    std::cerr << "vboxc: error: --check, --emit, -o and --run choose different actions; give one\n";
    return ExitUsage;
  }
  Action action;
  if (o.emit == "tokens") action = Action::Tokens;
  else if (o.emit == "ast") action = Action::Ast;
  else if (o.emit == "scene") action = Action::Scene;
  else if (o.emit == "ir") action = Action::Llvm;
  else if (!o.output.empty()) action = Action::Executable;
  else if (o.run) action = Action::Run;
  else if (o.check) action = Action::Check;
  else if (o.study.active()) action = Action::Scene; // the study starts from the analysed scene
  else if (!o.emitJob.empty()) action = Action::Check; // then the job script (emitJobScript)
  else {
    std::cerr << "vboxc: error: no action given; use --check, -o FILE, --run or --emit=tokens|ast|scene|ir\n";
    return ExitUsage;
  }
  if (!o.emitJob.empty()) {
    if (o.inputs.size() != 1) {
      std::cerr << "vboxc: error: --emit-job takes one script\n";
      return ExitUsage;
    }
    return emitJobScript(o);
  }
  if (o.cores || !o.jobName.empty() || !o.sweep.empty()) {
    std::cerr << "vboxc: error: --cores, --name and --sweep go with --emit-job\n";
    return ExitUsage;
  }
  if (!o.targetCpu.empty()) {
    auto target = vbox::codegen::chooseTarget(o.targetCpu);
    if (!target) {
      std::cerr << "vboxc: error: " << llvm::toString(target.takeError()) << "\n";
      return ExitUsage;
    }
  }
  if (action > Action::Check && o.inputs.size() != 1) {
    std::cerr << "vboxc: error: -o, --run and --emit=scene|ir take one script\n";
    return ExitUsage;
  }
  return runPipeline(action, o);
}
