// Pipeline: the whole compiler after the checker, written once (STYLE.md §2): the Scene IR
// passes, lowering, internalisation, retargeting and the LLVM pipeline, then one of the
// three ends: print the IR, write an executable, or run in-process through the JIT.
#pragma once

#include "codegen/Optimizer.h"
#include "codegen/TargetSelection.h"
#include "ir/Issue.h"
#include "ir/Scene.h"

#include <llvm/ADT/SmallVector.h>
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

/// A lowered scene, verified and retargeted; each end optimises it at `level`.
struct CompiledScene {
  std::unique_ptr<llvm::LLVMContext> context;
  std::unique_ptr<llvm::Module> module;
  TargetChoice target;
  std::unique_ptr<llvm::TargetMachine> machine;
  OptLevel level = OptLevel::O3;
};

/// Lowers an analysed scene. Script problems go to `issues` (null result); LLVM-level
/// failures come back as the error.
llvm::Expected<std::unique_ptr<CompiledScene>> compileScene(const ir::Scene &scene,
                                                            const CompileOptions &options,
                                                            std::vector<ir::Issue> &issues);

/// The module optimised as one, as LLVM assembly text (`--emit-ir`). The programs' kernels
/// are optimised in parts of their own (objectFiles), to the same code. Each end uses the
/// scene up: this one optimises its module in place.
std::string moduleText(CompiledScene &compiled);

/// The module optimised and compiled on the machine's cores: the rest of the scene and each
/// step kernel as an object of its own (KernelPartition.h), largest first. Uses the scene up:
/// its module keeps only declarations of the kernels.
llvm::Expected<std::vector<llvm::SmallVector<char, 0>>> objectFiles(CompiledScene &compiled);

/// The objects plus the runtime, linked into `output` (`-o`).
llvm::Error writeExecutable(CompiledScene &compiled, const std::string &output);

/// Runs the scene's main in-process (`--run`) with `args` as its options; its exit code.
llvm::Expected<int> runInProcess(std::unique_ptr<CompiledScene> compiled,
                                 const std::string &programName,
                                 const std::vector<std::string> &args);

} // namespace vbox::codegen
