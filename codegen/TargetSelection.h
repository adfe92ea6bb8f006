// TargetSelection: the one place that chooses the CPU and builds TargetMachines, so the
// optimiser, the object emitter and the JIT agree on vector width and ABI (TOOLCHAIN.md).
#pragma once

#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>
#include <llvm/Target/TargetMachine.h>

#include <memory>
#include <string>

namespace vbox::codegen {

/// The machine generated code is built for.
struct TargetChoice {
  std::string triple;   ///< e.g. x86_64-pc-linux-gnu (the host's)
  std::string cpu;      ///< e.g. skylake-avx512; the host CPU unless overridden
  std::string features; ///< subtarget features, "+avx512f,..." (host features for the host
                        ///< CPU), and tuning ones such as "+prefer-no-gather"
};

/// The host, or `cpuOverride` (the `--target-cpu` value) with that CPU's default features;
/// either with the tuning features measured for its family (no gathers on AMD Zen).
/// Fails for a CPU name the target does not know, listing none (LLVM's list is long).
llvm::Expected<TargetChoice> chooseTarget(const std::string &cpuOverride);

/// A TargetMachine for `choice`: PIC, default code model, aggressive codegen, no FP
/// contraction (bit-identical results across JIT, AOT and the reference path).
llvm::Expected<std::unique_ptr<llvm::TargetMachine>> createTargetMachine(const TargetChoice &choice);

/// Sets the module's triple and data layout to `machine`'s, and rewrites every function's
/// target-cpu/target-features/tune-cpu to the chosen CPU: the embedded bitcode was compiled
/// for generic x86-64 and would otherwise be vectorised at SSE2 width.
void retargetModule(llvm::Module &module, const llvm::TargetMachine &machine);

} // namespace vbox::codegen
