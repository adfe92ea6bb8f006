// KernelPartition: the step kernels split off a scene module, for parallel compilation
// (docs/compiler.md "Parallel compilation").
#include "codegen/KernelPartition.h"
#include "codegen/LowerScene.h"

#include <llvm/ADT/SmallPtrSet.h>
#include <llvm/ADT/SmallVector.h>
#include <llvm/Bitcode/BitcodeReader.h>
#include <llvm/Bitcode/BitcodeWriter.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/GlobalVariable.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/Transforms/Utils/Cloning.h>
#include <llvm/Transforms/Utils/ValueMapper.h>

namespace vbox::codegen {
namespace {

using Uses = llvm::SmallPtrSet<const llvm::GlobalValue *, 16>;

bool isKernel(const llvm::Function &function) {
  return !function.isDeclaration() && (function.getName().starts_with(kForcesKernelPrefix) ||
                                       function.getName().starts_with(kIntegrateKernelPrefix));
}

// The definitions `kernel` uses, directly or through other definitions and constants (itself
// included). False where one is a global variable that is not constant, an alias or an ifunc.
bool collectUses(const llvm::Function &kernel, Uses &uses) {
  std::vector<const llvm::Value *> work{&kernel};
  llvm::SmallPtrSet<const llvm::Constant *, 16> constants;
  uses.insert(&kernel);
  auto visit = [&](const llvm::Value *value) {
    if (const auto *global = llvm::dyn_cast<llvm::GlobalValue>(value)) {
      if (!global->isDeclaration() && uses.insert(global).second)
        work.push_back(global);
    } else if (const auto *constant = llvm::dyn_cast<llvm::Constant>(value)) {
      if (constants.insert(constant).second)
        work.push_back(constant);
    }
  };
  while (!work.empty()) {
    const llvm::Value *value = work.back();
    work.pop_back();
    if (const auto *function = llvm::dyn_cast<llvm::Function>(value)) {
      for (const llvm::Use &operand : function->operands()) // personality, prefix data
        visit(operand.get());
      for (const llvm::BasicBlock &block : *function)
        for (const llvm::Instruction &instruction : block)
          for (const llvm::Use &operand : instruction.operands())
            visit(operand.get());
    } else if (const auto *variable = llvm::dyn_cast<llvm::GlobalVariable>(value)) {
      if (!variable->isConstant())
        return false;
      if (variable->hasInitializer())
        visit(variable->getInitializer());
    } else if (llvm::isa<llvm::GlobalValue>(value)) {
      return false;
    } else {
      for (const llvm::Use &operand : llvm::cast<llvm::Constant>(value)->operands())
        visit(operand.get());
    }
  }
  return true;
}

// Declarations nothing in `module` uses (the rest's functions a copy declares).
void dropUnusedDeclarations(llvm::Module &module) {
  for (llvm::Function &function : llvm::make_early_inc_range(module))
    if (function.isDeclaration() && function.use_empty())
      function.eraseFromParent();
  for (llvm::GlobalVariable &variable : llvm::make_early_inc_range(module.globals()))
    if (variable.isDeclaration() && variable.use_empty())
      variable.eraseFromParent();
}

// `module` in a context of its own: LLVM passes may run on two modules at once only where
// they share no context.
llvm::Expected<ModulePart> inOwnContext(const llvm::Module &module) {
  llvm::SmallVector<char, 0> bitcode;
  llvm::raw_svector_ostream out(bitcode);
  llvm::WriteBitcodeToFile(module, out);
  ModulePart part;
  part.context = std::make_unique<llvm::LLVMContext>();
  auto parsed = llvm::parseBitcodeFile(
      llvm::MemoryBufferRef(llvm::StringRef(bitcode.data(), bitcode.size()), module.getName()),
      *part.context);
  if (!parsed)
    return parsed.takeError();
  part.module = std::move(*parsed);
  return part;
}

} // namespace

llvm::Expected<std::vector<ModulePart>> splitOffKernels(llvm::Module &module) {
  std::vector<llvm::Function *> kernels;
  for (llvm::Function &function : module)
    if (isKernel(function))
      kernels.push_back(&function);
  std::vector<Uses> uses(kernels.size());
  for (size_t k = 0; k < kernels.size(); ++k)
    if (!collectUses(*kernels[k], uses[k]))
      return std::vector<ModulePart>{};
  std::vector<ModulePart> parts;
  for (size_t k = 0; k < kernels.size(); ++k) {
    llvm::ValueToValueMapTy copies;
    std::unique_ptr<llvm::Module> copy = llvm::CloneModule(
        module, copies, [&](const llvm::GlobalValue *global) { return uses[k].count(global) > 0; });
    llvm::cast<llvm::Function>(copies[kernels[k]])->setLinkage(llvm::GlobalValue::ExternalLinkage);
    dropUnusedDeclarations(*copy);
    auto part = inOwnContext(*copy);
    if (!part)
      return part.takeError();
    parts.push_back(std::move(*part));
  }
  for (llvm::Function *kernel : kernels)
    kernel->deleteBody(); // an external declaration, defined by its part
  return parts;
}

} // namespace vbox::codegen
