// Pipeline: the whole compiler after the checker, written once (STYLE.md §2): the Scene IR
// passes, lowering, internalisation, retargeting and the LLVM pipeline, then one of the
// three ends: print the IR, write an executable, or run in-process through the JIT.
#pragma once

#include "codegen/Optimizer.h"
#include "codegen/TargetSelection.h"
#include "ir/Issue.h"
#include "ir/Scene.h"

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>

#include <memory>
#include <string>
#include <vector>

namespace vbox::codegen {

/// Verifier, material table, feature set, stability estimate. False on an error.
bool runScenePasses(ir::Scene &scene, std::vector<ir::Issue> &issues);

struct CompileOptions {
  bool specialise = true;      ///< false: --no-specialize
  OptLevel level = OptLevel::O3;
  std::string targetCpu;       ///< --target-cpu; empty: the host
};

struct CompiledScene {
  std::unique_ptr<llvm::LLVMContext> context;
  std::unique_ptr<llvm::Module> module;
  TargetChoice target;
  std::unique_ptr<llvm::TargetMachine> machine;
};

/// Lowers an analysed scene and optimises it. Script problems go to `issues` (null result);
/// LLVM-level failures come back as the error.
llvm::Expected<std::unique_ptr<CompiledScene>> compileScene(const ir::Scene &scene,
                                                            const CompileOptions &options,
                                                            std::vector<ir::Issue> &issues);

/// The module as LLVM assembly text (`--emit-ir`).
std::string moduleText(const CompiledScene &compiled);

/// Object file plus the runtime, linked into `output` (`-o`).
llvm::Error writeExecutable(CompiledScene &compiled, const std::string &output);

/// Runs the scene's main in-process (`--run`) with `args` as its options; its exit code.
llvm::Expected<int> runInProcess(std::unique_ptr<CompiledScene> compiled,
                                 const std::string &programName,
                                 const std::vector<std::string> &args);

} // namespace vbox::codegen
