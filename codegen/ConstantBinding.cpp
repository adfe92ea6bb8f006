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

namespace {

/// The chunk's definition, checked to take its config pointer first.
llvm::Expected<llvm::Function *> chunkFunction(llvm::Module &module, const std::string &chunkName) {
  llvm::Function *chunk = module.getFunction(chunkName);
  if (!chunk || chunk->isDeclaration())
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "kernel bitcode has no definition of '%s'", chunkName.c_str());
  llvm::FunctionType *type = chunk->getFunctionType();
  if (type->getNumParams() == 0 || !type->getParamType(0)->isPointerTy())
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "kernel '%s' does not take its config pointer first",
                                   chunkName.c_str());
  return chunk;
}

/// A new external function of `type` with the chunk's function attributes (target-cpu etc.
/// are rewritten later by retargetModule).
llvm::Function *entryLike(llvm::Module &module, llvm::Function &chunk, llvm::FunctionType *type,
                          const std::string &name) {
  auto *entry = llvm::Function::Create(type, llvm::GlobalValue::ExternalLinkage, name, module);
  entry->setAttributes(llvm::AttributeList::get(module.getContext(),
                                                chunk.getAttributes().getFnAttrs(),
                                                chunk.getAttributes().getRetAttrs(), {}));
  return entry;
}

/// Calls `chunk(config, rest...)` always-inline and returns its result.
void callAndReturn(llvm::IRBuilder<> &builder, llvm::Function &chunk, llvm::Value *config,
                   llvm::iterator_range<llvm::Function::arg_iterator> rest) {
  std::vector<llvm::Value *> args{config};
  for (llvm::Argument &arg : rest)
    args.push_back(&arg);
  llvm::CallInst *call = builder.CreateCall(&chunk, args);
  call->addFnAttr(llvm::Attribute::AlwaysInline);
  if (call->getType()->isVoidTy())
    builder.CreateRetVoid();
  else
    builder.CreateRet(call);
}

} // namespace

llvm::Expected<llvm::Function *> defineSpecialisedEntry(llvm::Module &module,
                                                        const std::string &chunkName,
                                                        llvm::GlobalVariable &config,
                                                        const std::string &specialisedName) {
  auto chunk = chunkFunction(module, chunkName);
  if (!chunk)
    return chunk.takeError();
  llvm::FunctionType *chunkType = (*chunk)->getFunctionType();
  auto *type = llvm::FunctionType::get(chunkType->getReturnType(),
                                       chunkType->params().drop_front(), false);
  llvm::Function *entry = entryLike(module, **chunk, type, specialisedName);
  llvm::IRBuilder<> builder(llvm::BasicBlock::Create(module.getContext(), "entry", entry));
  callAndReturn(builder, **chunk, &config, entry->args());
  return entry;
}

llvm::Expected<llvm::Function *> defineFieldBoundEntry(llvm::Module &module,
                                                       const std::string &chunkName,
                                                       std::uint64_t configSize,
                                                       std::uint64_t configAlign,
                                                       const std::vector<ConstantField> &fields,
                                                       const std::vector<MaskedField> &masked,
                                                       const std::string &specialisedName) {
  auto chunk = chunkFunction(module, chunkName);
  if (!chunk)
    return chunk.takeError();
  for (const ConstantField &field : fields)
    if (field.offset + field.bytes.size() > configSize)
      return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                     "constant field at offset %llu overruns the %llu-byte config",
                                     static_cast<unsigned long long>(field.offset),
                                     static_cast<unsigned long long>(configSize));
  for (const MaskedField &field : masked)
    if (field.offset + field.bytes > configSize ||
        !(field.bytes == 1 || field.bytes == 2 || field.bytes == 4 || field.bytes == 8))
      return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                     "masked field at offset %llu is not an integer of the config",
                                     static_cast<unsigned long long>(field.offset));
  auto &context = module.getContext();
  llvm::Function *entry =
      entryLike(module, **chunk, (*chunk)->getFunctionType(), specialisedName);
  llvm::IRBuilder<> builder(llvm::BasicBlock::Create(context, "entry", entry));
  auto *i8 = builder.getInt8Ty();
  const llvm::Align align(configAlign);
  llvm::AllocaInst *local =
      builder.CreateAlloca(llvm::ArrayType::get(i8, configSize), nullptr, "config");
  local->setAlignment(align);
  builder.CreateMemCpy(local, align, entry->getArg(0), align, configSize);
  for (const ConstantField &field : fields) {
    llvm::Value *at = builder.CreateConstInBoundsGEP1_64(i8, local, field.offset);
    // Integer stores of the field's width let SROA forward them to loads of any type.
    const std::size_t size = field.bytes.size();
    if (size == 1 || size == 2 || size == 4 || size == 8) {
      std::uint64_t bits = 0;
      for (std::size_t k = 0; k < size; ++k)
        bits |= static_cast<std::uint64_t>(field.bytes[k]) << (8 * k);
      builder.CreateAlignedStore(builder.getIntN(8 * size, bits), at,
                                 llvm::commonAlignment(align, field.offset));
    } else {
      llvm::GlobalVariable *bytes = bindConstantGlobal(
          module, specialisedName + ".field", field.bytes, 1);
      builder.CreateMemCpy(at, llvm::commonAlignment(align, field.offset), bytes,
                           llvm::Align(1), size);
    }
  }
  for (const MaskedField &field : masked) {
    llvm::Value *at = builder.CreateConstInBoundsGEP1_64(i8, local, field.offset);
    llvm::IntegerType *type = builder.getIntNTy(8 * field.bytes);
    const llvm::Align fieldAlign = llvm::commonAlignment(align, field.offset);
    llvm::Value *value = builder.CreateAlignedLoad(type, at, fieldAlign);
    value = builder.CreateAnd(value, llvm::ConstantInt::get(type, ~field.clear));
    value = builder.CreateOr(value, llvm::ConstantInt::get(type, field.set));
    builder.CreateAlignedStore(value, at, fieldAlign);
  }
  auto rest = llvm::make_range(std::next(entry->arg_begin()), entry->arg_end());
  callAndReturn(builder, **chunk, local, rest);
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
