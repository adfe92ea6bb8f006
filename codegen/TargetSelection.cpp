// TargetSelection: the one place that chooses the CPU and builds TargetMachines, so the
// optimiser, the object emitter and the JIT agree on vector width and ABI (TOOLCHAIN.md).
#include "codegen/TargetSelection.h"

#include <llvm/ADT/StringMap.h>
#include <llvm/MC/MCSubtargetInfo.h>
#include <llvm/MC/TargetRegistry.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/TargetParser/Host.h>
#include <llvm/TargetParser/SubtargetFeature.h>

#include <mutex>

namespace vbox::codegen {
namespace {

void initialiseNativeTarget() {
  static std::once_flag once;
  std::call_once(once, [] {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
    llvm::InitializeNativeTargetAsmParser();
  });
}

std::string hostFeatures() {
  llvm::SubtargetFeatures features;
  for (const auto &feature : llvm::sys::getHostCPUFeatures())
    features.AddFeature(feature.first(), feature.second);
  return features.getString();
}

// Tuning LLVM's CPU models leave out. On AMD Zen the vectoriser's gathers of body B's fields
// (vgatherqpd) are slower than the scalar loads and inserts it uses without them: on a Zen 5
// host the push_10k push took 0.526 against 0.585 s on one thread, the same bits
// (docs/performance.md, "Gathers on AMD Zen").
void addTuning(TargetChoice &choice) {
  if (llvm::StringRef(choice.cpu).starts_with("znver"))
    choice.features += choice.features.empty() ? "+prefer-no-gather" : ",+prefer-no-gather";
}

} // namespace

llvm::Expected<TargetChoice> chooseTarget(const std::string &cpuOverride) {
  initialiseNativeTarget();
  TargetChoice choice;
  choice.triple = llvm::sys::getProcessTriple();
  if (cpuOverride.empty() || cpuOverride == "native") {
    choice.cpu = llvm::sys::getHostCPUName().str();
    choice.features = hostFeatures();
    addTuning(choice);
    return choice;
  }
  std::string error;
  const llvm::Target *target = llvm::TargetRegistry::lookupTarget(choice.triple, error);
  if (!target)
    return llvm::createStringError(llvm::inconvertibleErrorCode(), "%s", error.c_str());
  std::unique_ptr<llvm::MCSubtargetInfo> info(
      target->createMCSubtargetInfo(choice.triple, "", ""));
  if (!info || !info->isCPUStringValid(cpuOverride))
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "unknown target CPU '%s' for %s (try e.g. x86-64-v3, "
                                   "skylake-avx512, znver4)",
                                   cpuOverride.c_str(), choice.triple.c_str());
  choice.cpu = cpuOverride;
  addTuning(choice);
  return choice;
}

llvm::Expected<std::unique_ptr<llvm::TargetMachine>> createTargetMachine(const TargetChoice &choice) {
  initialiseNativeTarget();
  std::string error;
  const llvm::Target *target = llvm::TargetRegistry::lookupTarget(choice.triple, error);
  if (!target)
    return llvm::createStringError(llvm::inconvertibleErrorCode(), "%s", error.c_str());
  llvm::TargetOptions options;
  options.AllowFPOpFusion = llvm::FPOpFusion::Strict;
  options.FunctionSections = true; // lets the linker's --gc-sections drop what is unused
  options.DataSections = true;
  std::unique_ptr<llvm::TargetMachine> machine(target->createTargetMachine(
      choice.triple, choice.cpu, choice.features, options, llvm::Reloc::PIC_, std::nullopt,
      llvm::CodeGenOptLevel::Aggressive));
  if (!machine)
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "cannot create a target machine for %s (cpu %s)",
                                   choice.triple.c_str(), choice.cpu.c_str());
  return machine;
}

void retargetModule(llvm::Module &module, const llvm::TargetMachine &machine) {
  module.setTargetTriple(machine.getTargetTriple().str());
  module.setDataLayout(machine.createDataLayout());
  const std::string cpu = machine.getTargetCPU().str();
  const std::string features = machine.getTargetFeatureString().str();
  // LLVM's x86 tuning vectorises at 256 bits even where AVX-512 exists; the kernels' blocks
  // run faster at 512 on the host this was measured on (docs/performance.md, "The pair
  // block's own loads"): the same operations per lane, so the same bits.
  const bool wide = machine.getMCSubtargetInfo()->checkFeatures("+avx512f");
  for (llvm::Function &function : module) {
    if (function.isDeclaration())
      continue;
    function.addFnAttr("target-cpu", cpu);
    function.addFnAttr("tune-cpu", cpu);
    if (wide)
      function.addFnAttr("prefer-vector-width", "512");
    if (features.empty())
      function.removeFnAttr("target-features");
    else
      function.addFnAttr("target-features", features);
  }
}

} // namespace vbox::codegen
