// ConstantBinding: binds a kernel's POD config to a constant global and exposes specialised
// entry points, so the optimiser folds the scene's flags and constants (ARCHITECTURE.md §2).
#pragma once

#include <llvm/IR/GlobalVariable.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vbox::codegen {

/// Adds `@name = internal constant [N x i8] <bytes>` aligned to `alignment`: the object
/// representation of a POD config (e.g. KernelConfig) as the compiler fills it. Loads of any
/// field through a pointer to it constant-fold, whatever the field's type.
llvm::GlobalVariable *bindConstantGlobal(llvm::Module &module, const std::string &name,
                                         std::span<const std::uint8_t> bytes,
                                         std::uint64_t alignment);

/// Defines `void specialisedName(rest...)` that calls `chunkName(config, rest...)`: the chunk
/// entry point `(const Config*, View*, uint64 begin, uint64 end)` with its first argument bound
/// to `config`. The call is marked always-inline so that, after internalisation, the generic
/// body exists only in its specialised copies. Fails if `chunkName` is missing or takes no
/// pointer first.
llvm::Expected<llvm::Function *> defineSpecialisedEntry(llvm::Module &module,
                                                        const std::string &chunkName,
                                                        llvm::GlobalVariable &config,
                                                        const std::string &specialisedName);

/// Gives internal linkage to every definition not named in `exported`, so dead kernels and
/// helpers are deleted and the rest are free to be specialised. Declarations (runtime
/// functions the module calls) are untouched.
void internaliseAllBut(llvm::Module &module, const std::vector<std::string> &exported);

} // namespace vbox::codegen
