// Optimizer: the new pass manager's default pipelines over a scene module, for the chosen CPU.
#pragma once

#include <llvm/IR/Module.h>
#include <llvm/Target/TargetMachine.h>

namespace vbox::codegen {

enum class OptLevel { O0, O3 };

/// Runs `buildO0DefaultPipeline` or `buildPerModuleDefaultPipeline(O3)` with `machine`'s
/// target analyses (vector widths, costs), so loops vectorise for the chosen CPU.
void optimiseModule(llvm::Module &module, llvm::TargetMachine &machine, OptLevel level);

} // namespace vbox::codegen
