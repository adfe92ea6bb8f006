// ObjectEmitter: writes a module as a relocatable ELF object for the system linker.
#include "codegen/ObjectEmitter.h"

#include <llvm/IR/LegacyPassManager.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/raw_ostream.h>

namespace vbox::codegen {

llvm::Expected<llvm::SmallVector<char, 0>> emitObject(llvm::Module &module,
                                                       llvm::TargetMachine &machine) {
  llvm::SmallVector<char, 0> object;
  llvm::raw_svector_ostream out(object);
  // Machine-code emission still runs on the legacy pass manager in LLVM 19.
  llvm::legacy::PassManager passes;
  if (machine.addPassesToEmitFile(passes, out, nullptr, llvm::CodeGenFileType::ObjectFile))
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "the target cannot emit object files");
  passes.run(module);
  return object;
}

llvm::Error writeObjectFile(const llvm::SmallVector<char, 0> &object, const std::string &path) {
  std::error_code error;
  llvm::raw_fd_ostream out(path, error, llvm::sys::fs::OF_None);
  if (error)
    return llvm::createStringError(error, "cannot write object file '%s': %s", path.c_str(),
                                   error.message().c_str());
  out.write(object.data(), object.size());
  out.flush();
  if (out.has_error())
    return llvm::createStringError(out.error(), "cannot write object file '%s'", path.c_str());
  return llvm::Error::success();
}

llvm::Error emitObjectFile(llvm::Module &module, llvm::TargetMachine &machine,
                           const std::string &path) {
  auto object = emitObject(module, machine);
  if (!object)
    return object.takeError();
  return writeObjectFile(*object, path);
}

} // namespace vbox::codegen
