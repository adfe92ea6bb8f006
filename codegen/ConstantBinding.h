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

/// A field of a POD config fixed at compile time: its byte offset and object representation.
struct ConstantField {
  std::uint64_t offset = 0;
  std::vector<std::uint8_t> bytes;
};

/// An integer field whose bits are partly fixed: value = (caller's value & ~clear) | set.
/// Used for feature words: bits of absent features are cleared, so their code folds away,
/// while the bits of present features still come from the caller.
struct MaskedField {
  std::uint64_t offset = 0;
  unsigned bytes = 4; // 1, 2, 4 or 8
  std::uint64_t clear = 0, set = 0;
};

/// Builds a ConstantField from a field of `config` (e.g. `fieldOf(cfg, cfg.dt)`).
template <class Config, class Field>
ConstantField fieldOf(const Config &config, const Field &field) {
  const auto *base = reinterpret_cast<const std::uint8_t *>(&config);
  const auto *at = reinterpret_cast<const std::uint8_t *>(&field);
  return {static_cast<std::uint64_t>(at - base), std::vector<std::uint8_t>(at, at + sizeof(Field))};
}

/// Defines `specialisedName` with the chunk's own signature `(const Config*, rest...)`: it
/// copies the caller's config (`configSize` bytes, aligned `configAlign`) to a local, writes
/// `fields` (then `masked`) over it and calls the chunk on the local. After inlining and SROA, loads of the
/// fixed fields are constants (absent features fold away) while the others still come from
/// the caller's config, so run-time values such as a FRAC time step keep working.
llvm::Expected<llvm::Function *> defineFieldBoundEntry(llvm::Module &module,
                                                       const std::string &chunkName,
                                                       std::uint64_t configSize,
                                                       std::uint64_t configAlign,
                                                       const std::vector<ConstantField> &fields,
                                                       const std::vector<MaskedField> &masked,
                                                       const std::string &specialisedName);

/// Gives internal linkage to every definition not named in `exported`, so dead kernels and
/// helpers are deleted and the rest are free to be specialised. Declarations (runtime
/// functions the module calls) are untouched.
void internaliseAllBut(llvm::Module &module, const std::vector<std::string> &exported);

} // namespace vbox::codegen
