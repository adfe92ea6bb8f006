// BitcodeLoader: turns embedded runtime bitcode into an llvm::Module (ARCHITECTURE.md §2).
#pragma once

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/Error.h>

#include <memory>
#include <string_view>

namespace vbox::codegen {

/// Parses `bytes` (a whole .bc file, e.g. from vbox::bitcode::<name>()) into a module of
/// `context`, fully materialised, named `name`. Fails with the reader's message on bad bytes.
llvm::Expected<std::unique_ptr<llvm::Module>> loadBitcode(llvm::LLVMContext &context,
                                                          std::string_view bytes,
                                                          std::string_view name);

} // namespace vbox::codegen
