// BitcodeLoader: turns embedded runtime bitcode into an llvm::Module (ARCHITECTURE.md §2).
#include "codegen/BitcodeLoader.h"

#include <llvm/Bitcode/BitcodeReader.h>
#include <llvm/Support/MemoryBuffer.h>

namespace vbox::codegen {

llvm::Expected<std::unique_ptr<llvm::Module>> loadBitcode(llvm::LLVMContext &context,
                                                          std::string_view bytes,
                                                          std::string_view name) {
  llvm::MemoryBufferRef buffer(llvm::StringRef(bytes.data(), bytes.size()),
                               llvm::StringRef(name.data(), name.size()));
  auto module = llvm::parseBitcodeFile(buffer, context);
  if (!module)
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "cannot read embedded bitcode '%.*s': %s",
                                   static_cast<int>(name.size()), name.data(),
                                   llvm::toString(module.takeError()).c_str());
  (*module)->setModuleIdentifier(llvm::StringRef(name.data(), name.size()));
  return std::move(*module);
}

} // namespace vbox::codegen
