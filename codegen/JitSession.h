// JitSession: ORC LLJIT in-process for `vboxc --run`, with the runtime's C ABI registered
// explicitly (TOOLCHAIN.md: process-symbol search alone did not find it).
#pragma once

#include "codegen/TargetSelection.h"

#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>

#include <memory>
#include <string>
#include <vector>

namespace vbox::codegen {

/// A function or datum of the host process that jitted code may call or read by name.
struct HostSymbol {
  std::string name;
  const void *address;
};

class JitSession {
public:
  /// A JIT for `choice` (the same CPU the module was optimised for). Symbols not in the
  /// registered table resolve against the process (libc, libm, libgomp).
  static llvm::Expected<std::unique_ptr<JitSession>> create(const TargetChoice &choice);

  /// Registers `symbols` as absolute addresses; call before adding modules that use them.
  llvm::Error defineHostSymbols(const std::vector<HostSymbol> &symbols);

  /// Hands over an optimised module; it is compiled to machine code on first lookup.
  llvm::Error addModule(std::unique_ptr<llvm::LLVMContext> context,
                        std::unique_ptr<llvm::Module> module);

  /// Hands over a relocatable object (emitObject's); it is linked on first lookup.
  llvm::Error addObject(std::unique_ptr<llvm::MemoryBuffer> object);

  /// The address of `name`, compiling what it needs; fails with the JIT's message.
  llvm::Expected<void *> lookup(const std::string &name);

private:
  explicit JitSession(std::unique_ptr<llvm::orc::LLJIT> jit) : jit_(std::move(jit)) {}
  std::unique_ptr<llvm::orc::LLJIT> jit_;
};

} // namespace vbox::codegen
