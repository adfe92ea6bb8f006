// KernelPartition: a scene module split into parts that LLVM can optimise and compile on
// separate threads (each part has a context of its own), then link as one program.
#pragma once

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>

#include <memory>
#include <vector>

namespace vbox::codegen {

/// A module in a context of its own.
struct ModulePart {
  std::unique_ptr<llvm::LLVMContext> context;
  std::unique_ptr<llvm::Module> module;
};

/// Moves every step kernel of `module` (`vboxc_forces_N`, `vboxc_integrate_N`), with copies
/// of the internal functions and constants it uses, into a part of its own; `module` keeps
/// the rest and declares the kernels, which become external so that the parts link. The
/// kernels' code does not change: what a kernel calls is in its part, and the rest only takes
/// the kernels' addresses. Returns no parts, `module` unchanged, where a kernel uses a global
/// variable that is not constant (a copy would not be shared) or there is no kernel.
llvm::Expected<std::vector<ModulePart>> splitOffKernels(llvm::Module &module);

} // namespace vbox::codegen
