// Pipeline: the whole compiler after the checker, written once (STYLE.md §2): the Scene IR
// passes, lowering, internalisation, retargeting and the LLVM pipeline, then one of the
// three ends: print the IR, write an executable, or run in-process through the JIT.
#include "codegen/Pipeline.h"

#include "codegen/ConstantBinding.h"
#include "codegen/ExecutableLinker.h"
#include "codegen/JitSession.h"
#include "codegen/LowerScene.h"
#include "codegen/ObjectEmitter.h"
#include "generate/SceneCommands.h"
#include "draw/HistoryPlot.h"
#include "io/History.h"
#include "io/RunOutputs.h"
#include "ir/Passes.h"
#include "progress/RunSummary.h"
#include "progress/StepBar.h"
#include "select/Selector.h"
#include "vboxrt.h"
#include "vboxrt_outputs.h"

#include <llvm/IR/Verifier.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/raw_ostream.h>

namespace vbox::codegen {
namespace {

/// One function of each runtime object the scene support code calls, so a host of the JIT
/// (vboxc, built with ENABLE_EXPORTS) links those objects and exports their symbols.
[[gnu::used]] const void *const kRuntimeAnchors[] = {
    reinterpret_cast<const void *>(&vbox_create),
    reinterpret_cast<const void *>(&vbox_save_checkpoint),
    reinterpret_cast<const void *>(&vbox::io::historyCsv),
    reinterpret_cast<const void *>(&vbox::draw::drawHistoryPlot),
    reinterpret_cast<const void *>(&vbox::runGen),
    reinterpret_cast<const void *>(&vbox::validateInterval),
    reinterpret_cast<const void *>(&vbox::progress::formatSummary),
    reinterpret_cast<const void *>(&vbox::progress::stepBarModeFor),
};
/// The two member functions among them, kept as what they are (a member pointer is no
/// object pointer).
[[gnu::used]] vbox::io::IoStatus (vbox::io::RunOutputs::*const kRunOutputsAnchors[])(
    const vbox::World &) = {&vbox::io::RunOutputs::print, &vbox::io::RunOutputs::ps};

} // namespace

bool runScenePasses(ir::Scene &scene, std::vector<ir::Issue> &issues) {
  ir::ScenePassManager passes;
  passes.add(ir::createVerifierPass());
  passes.add(ir::createMaterialTablePass());
  passes.add(ir::createFeatureSetPass());
  passes.add(ir::createStabilityEstimatePass());
  return passes.run(scene, issues);
}

llvm::Expected<std::unique_ptr<CompiledScene>> compileScene(const ir::Scene &scene,
                                                            const CompileOptions &options,
                                                            std::vector<ir::Issue> &issues) {
  auto compiled = std::make_unique<CompiledScene>();
  auto target = chooseTarget(options.targetCpu);
  if (!target)
    return target.takeError();
  compiled->target = *target;
  auto machine = createTargetMachine(compiled->target);
  if (!machine)
    return machine.takeError();
  compiled->machine = std::move(*machine);

  compiled->context = std::make_unique<llvm::LLVMContext>();
  compiled->module = lowerScene(scene, *compiled->context, {options.specialise}, issues);
  if (!compiled->module)
    return nullptr;
  internaliseAllBut(*compiled->module, {"main"});
  retargetModule(*compiled->module, *compiled->machine);
  std::string problems;
  llvm::raw_string_ostream out(problems);
  if (llvm::verifyModule(*compiled->module, &out))
    return llvm::createStringError(llvm::inconvertibleErrorCode(),
                                   "internal error: the lowered module is invalid:\n%s",
                                   problems.c_str());
  optimiseModule(*compiled->module, *compiled->machine, options.level);
  return compiled;
}

std::string moduleText(const CompiledScene &compiled) {
  std::string text;
  llvm::raw_string_ostream out(text);
  compiled.module->print(out, nullptr);
  return text;
}

llvm::Error writeExecutable(CompiledScene &compiled, const std::string &output) {
  llvm::SmallString<128> object;
  if (std::error_code error = llvm::sys::fs::createTemporaryFile("vboxc", "o", object))
    return llvm::createStringError(error, "cannot create a temporary object file");
  struct Remove {
    llvm::SmallString<128> &path;
    ~Remove() { llvm::sys::fs::remove(path); }
  } remove{object};
  if (llvm::Error error = emitObjectFile(*compiled.module, *compiled.machine, std::string(object)))
    return error;
  LinkRequest link;
  link.output = output;
  link.inputs = {std::string(object), VBOXC_RUNTIME_LIBRARY};
  // --as-needed: a program whose scene draws nothing does not depend on cairo at all.
  link.extraFlags = {"-Wl,--as-needed", "-lcairo", "-ljpeg", "-lz", "-lxxhash", "-lm"};
  return linkExecutable(link);
}

llvm::Expected<int> runInProcess(std::unique_ptr<CompiledScene> compiled,
                                 const std::string &programName,
                                 const std::vector<std::string> &args) {
  auto jit = JitSession::create(compiled->target);
  if (!jit)
    return jit.takeError();
  if (llvm::Error error =
          (*jit)->addModule(std::move(compiled->context), std::move(compiled->module)))
    return std::move(error);
  auto address = (*jit)->lookup("main");
  if (!address)
    return address.takeError();
  std::vector<std::string> storage{programName};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char *> argv;
  for (std::string &arg : storage)
    argv.push_back(arg.data());
  argv.push_back(nullptr);
  auto *main = reinterpret_cast<int (*)(int, char **)>(*address);
  return main(static_cast<int>(storage.size()), argv.data());
}

} // namespace vbox::codegen
