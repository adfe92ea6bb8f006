// JitSession: ORC LLJIT in-process for `vboxc --run`, with the runtime's C ABI registered
// explicitly (TOOLCHAIN.md: process-symbol search alone did not find it).
#include "codegen/JitSession.h"

#include <llvm/ExecutionEngine/Orc/Core.h>
#include <llvm/ExecutionEngine/Orc/ExecutionUtils.h>
#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/ExecutionEngine/Orc/ThreadSafeModule.h>
#include <llvm/TargetParser/SubtargetFeature.h>

namespace vbox::codegen {

llvm::Expected<std::unique_ptr<JitSession>> JitSession::create(const TargetChoice &choice) {
  llvm::orc::JITTargetMachineBuilder machine{llvm::Triple(choice.triple)};
  machine.setCPU(choice.cpu);
  machine.addFeatures(llvm::SubtargetFeatures(choice.features).getFeatures());
  machine.setCodeGenOptLevel(llvm::CodeGenOptLevel::Aggressive);
  machine.setRelocationModel(llvm::Reloc::PIC_);
  machine.getOptions().AllowFPOpFusion = llvm::FPOpFusion::Strict;

  auto jit = llvm::orc::LLJITBuilder().setJITTargetMachineBuilder(std::move(machine)).create();
  if (!jit)
    return jit.takeError();
  auto process = llvm::orc::DynamicLibrarySearchGenerator::GetForCurrentProcess(
      (*jit)->getDataLayout().getGlobalPrefix());
  if (!process)
    return process.takeError();
  (*jit)->getMainJITDylib().addGenerator(std::move(*process));
  return std::unique_ptr<JitSession>(new JitSession(std::move(*jit)));
}

llvm::Error JitSession::defineHostSymbols(const std::vector<HostSymbol> &symbols) {
  llvm::orc::SymbolMap table;
  for (const HostSymbol &symbol : symbols)
    table[jit_->mangleAndIntern(symbol.name)] = llvm::orc::ExecutorSymbolDef(
        llvm::orc::ExecutorAddr::fromPtr(symbol.address),
        llvm::JITSymbolFlags::Exported | llvm::JITSymbolFlags::Callable);
  return jit_->getMainJITDylib().define(llvm::orc::absoluteSymbols(std::move(table)));
}

llvm::Error JitSession::addModule(std::unique_ptr<llvm::LLVMContext> context,
                                  std::unique_ptr<llvm::Module> module) {
  return jit_->addIRModule(
      llvm::orc::ThreadSafeModule(std::move(module), std::move(context)));
}

llvm::Error JitSession::addObject(std::unique_ptr<llvm::MemoryBuffer> object) {
  return jit_->addObjectFile(std::move(object));
}

llvm::Expected<void *> JitSession::lookup(const std::string &name) {
  auto address = jit_->lookup(name);
  if (!address)
    return address.takeError();
  return address->toPtr<void *>();
}

} // namespace vbox::codegen
