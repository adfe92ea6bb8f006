// LowerScene: Scene IR -> LLVM module (ARCHITECTURE.md §1-§2). The module holds the engine's
// kernel bitcode and the scene support bitcode; `main` performs the ops in order, one support
// call each with literal arguments, and every run phase gets step kernels bound to what the
// phase's analyses proved (absent features cleared, uniform material as literals).
#pragma once

#include "ir/Issue.h"
#include "ir/Scene.h"

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>

#include <memory>
#include <vector>

namespace vbox::codegen {

/// The step kernels' names in a lowered module: the prefix and a number per kernel.
inline constexpr const char *kForcesKernelPrefix = "vboxc_forces_";
inline constexpr const char *kIntegrateKernelPrefix = "vboxc_integrate_";

struct LowerOptions {
  bool specialise = true; ///< false: --no-specialize, every phase on the reference kernels
};

/// Lowers an analysed scene. Ops this build cannot compile are errors in `issues` (at their
/// script lines), ops it ignores are warnings; returns null when an error was reported.
std::unique_ptr<llvm::Module> lowerScene(const ir::Scene &scene, llvm::LLVMContext &context,
                                         const LowerOptions &options,
                                         std::vector<ir::Issue> &issues);

} // namespace vbox::codegen
