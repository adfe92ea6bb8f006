// ObjectEmitter: writes a module as a relocatable ELF object for the system linker.
#pragma once

#include <llvm/ADT/SmallVector.h>

#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>
#include <llvm/Target/TargetMachine.h>

#include <string>

namespace vbox::codegen {

/// `module` (already retargeted to `machine`) as a relocatable object, in memory.
llvm::Expected<llvm::SmallVector<char, 0>> emitObject(llvm::Module &module,
                                                       llvm::TargetMachine &machine);

/// Writes an object (emitObject's) to a file at `path`.
llvm::Error writeObjectFile(const llvm::SmallVector<char, 0> &object, const std::string &path);

/// Emits `module` (already retargeted to `machine`) as an object file at `path`.
llvm::Error emitObjectFile(llvm::Module &module, llvm::TargetMachine &machine,
                           const std::string &path);

} // namespace vbox::codegen
