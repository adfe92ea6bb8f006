//===- FrontendFuzzer.cpp - libFuzzer over lexer, parser, checker, renderers -===//
// Any input must give diagnostics, never a crash, a hang or undefined behaviour
// (ISSUE 2: "no crash under fuzzing"). Built by clang-19 with
// -fsanitize=fuzzer,address,undefined from the front end's own sources.
#include "Checker.h"
#include "DiagnosticRenderer.h"
#include "Parser.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  vbox::SourceManager sm;
  vbox::DiagnosticsEngine diags;
  diags.setErrorLimit(30); // enough to exercise recovery; more only slows the fuzzer
  vbox::FileId file = sm.addBuffer("fuzz/input.py", std::string(reinterpret_cast<const char *>(data), size));
  vbox::Program program = vbox::parseBuffer(sm, file, diags);
  std::ostringstream ast;
  vbox::dumpAst(program, sm, ast);
  vbox::CheckOptions options;
  options.baseDirectory = FUZZ_FILES_DIR; // LOAD/RES names resolve among the fixtures
  vbox::checkProgram(std::move(program), sm, diags, options);
  diags.sortByLocation();
  std::ostringstream text, json;
  vbox::renderText(diags, sm, text, true);
  vbox::renderJson(diags, sm, json);
  return 0;
}
