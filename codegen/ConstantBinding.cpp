// ConstantBinding: binds a kernel's POD config to a constant global and exposes specialised
// entry points, so the optimiser folds the scene's flags and constants (ARCHITECTURE.md §2).
#include "codegen/ConstantBinding.h"

#include <llvm/ADT/StringSet.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/Transforms/IPO/Internalize.h>

namespace vbox::codegen {

llvm::GlobalVariable *bindConstantGlobal(llvm::Module &module, const std::string &name,
                                         std::span<const std::uint8_t> bytes,
                                         std::uint64_t alignment) {
  auto &context = module.getContext();
  auto *init = llvm::ConstantDataArray::get(
      context, llvm::ArrayRef<std::uint8_t>(bytes.data(), bytes.size()));
  auto *global = new llvm::GlobalVariable(module, init->getType(), /*isConstant=*/true,
                                          llvm::GlobalValue::InternalLinkage, init, name);
  global->setAlignment(llvm::Align(alignment));
  global->setUnnamedAddr(llvm::GlobalValue::UnnamedAddr::Global);
  return global;
}

llvm::Expected<llvm::Function *> defineSpecialisedEntry(llvm::Module &module,
                                                        const std::string &chunkName,
                                                        llvm::GlobalVariable &config,
                                                        const std::string &specialisedName) {
  llvm::Function *chunk = module.getFunction(chunkName);
  if (!chunk || chunk->isDeclaration())
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "kernel bitcode has no definition of '%s'", chunkName.c_str());
  llvm::FunctionType *chunkType = chunk->getFunctionType();
  if (chunkType->getNumParams() == 0 || !chunkType->getParamType(0)->isPointerTy())
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "kernel '%s' does not take its config pointer first",
                                   chunkName.c_str());

  auto rest = chunkType->params().drop_front();
  auto *type = llvm::FunctionType::get(chunkType->getReturnType(), rest, false);
  auto *entry = llvm::Function::Create(type, llvm::GlobalValue::ExternalLinkage,
                                       specialisedName, module);
  // The entry keeps the chunk's codegen attributes (target-cpu etc. are rewritten later).
  entry->copyAttributesFrom(chunk);
  entry->setAttributes(llvm::AttributeList::get(
      module.getContext(), chunk->getAttributes().getFnAttrs(),
      chunk->getAttributes().getRetAttrs(), {}));

  llvm::IRBuilder<> builder(llvm::BasicBlock::Create(module.getContext(), "entry", entry));
  std::vector<llvm::Value *> args{&config};
  for (llvm::Argument &arg : entry->args())
    args.push_back(&arg);
  llvm::CallInst *call = builder.CreateCall(chunk, args);
  call->addFnAttr(llvm::Attribute::AlwaysInline);
  if (type->getReturnType()->isVoidTy())
    builder.CreateRetVoid();
  else
    builder.CreateRet(call);
  return entry;
}

void internaliseAllBut(llvm::Module &module, const std::vector<std::string> &exported) {
  llvm::StringSet<> keep;
  for (const std::string &name : exported)
    keep.insert(name);
  llvm::internalizeModule(module, [&keep](const llvm::GlobalValue &value) {
    return keep.contains(value.getName());
  });
}

} // namespace vbox::codegen
