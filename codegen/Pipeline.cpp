// Pipeline: the whole compiler after the checker, written once (STYLE.md §2): the Scene IR
// passes, lowering, internalisation, retargeting and the LLVM pipeline, then one of the
// three ends: print the IR, write an executable, or run in-process through the JIT.
#include "codegen/Pipeline.h"

#include "codegen/ConstantBinding.h"
#include "codegen/ExecutableLinker.h"
#include "codegen/JitSession.h"
#include "codegen/KernelPartition.h"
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
#include <llvm/Support/SmallVectorMemoryBuffer.h>
#include <llvm/Support/ThreadPool.h>
#include <llvm/Support/raw_ostream.h>

#include <algorithm>
#include <numeric>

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
  compiled->level = options.level;
  return compiled;
}

std::string moduleText(CompiledScene &compiled) {
  optimiseModule(*compiled.module, *compiled.machine, compiled.level);
  std::string text;
  llvm::raw_string_ostream out(text);
  compiled.module->print(out, nullptr);
  return text;
}

llvm::Expected<std::vector<llvm::SmallVector<char, 0>>> objectFiles(CompiledScene &compiled) {
  auto parts = splitOffKernels(*compiled.module);
  if (!parts)
    return parts.takeError();
  std::vector<llvm::Module *> modules{compiled.module.get()};
  for (ModulePart &part : *parts)
    modules.push_back(part.module.get());
  // Largest first (by instructions), so that the last one to start is a small one.
  std::vector<size_t> size(modules.size(), 0);
  for (size_t m = 0; m < modules.size(); ++m)
    for (const llvm::Function &function : *modules[m])
      size[m] += function.getInstructionCount();
  std::vector<size_t> order(modules.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return size[a] > size[b]; });

  std::vector<llvm::SmallVector<char, 0>> objects(modules.size());
  std::vector<std::string> failures(modules.size());
  // Each part has a context and a TargetMachine of its own, so that the threads share no
  // LLVM state; as many threads as cores, at most one a part.
  llvm::DefaultThreadPool pool(llvm::optimal_concurrency(static_cast<unsigned>(modules.size())));
  for (size_t m : order)
    pool.async([&, m] {
      auto machine = createTargetMachine(compiled.target);
      if (!machine) {
        failures[m] = llvm::toString(machine.takeError());
        return;
      }
      optimiseModule(*modules[m], **machine, compiled.level);
      auto object = emitObject(*modules[m], **machine);
      if (object)
        objects[m] = std::move(*object);
      else
        failures[m] = llvm::toString(object.takeError());
    });
  pool.wait();
  for (const std::string &failure : failures)
    if (!failure.empty())
      return llvm::createStringError(llvm::inconvertibleErrorCode(), "%s", failure.c_str());
  return objects;
}

llvm::Error writeExecutable(CompiledScene &compiled, const std::string &output) {
  auto objects = objectFiles(compiled);
  if (!objects)
    return objects.takeError();
  struct Remove {
    std::vector<std::string> paths;
    ~Remove() {
      for (const std::string &path : paths)
        llvm::sys::fs::remove(path);
    }
  } remove;
  LinkRequest link;
  link.output = output;
  for (const llvm::SmallVector<char, 0> &object : *objects) {
    llvm::SmallString<128> path;
    if (std::error_code error = llvm::sys::fs::createTemporaryFile("vboxc", "o", path))
      return llvm::createStringError(error, "cannot create a temporary object file");
    remove.paths.emplace_back(path.str());
    if (llvm::Error error = writeObjectFile(object, std::string(path)))
      return error;
    link.inputs.push_back(std::string(path));
  }
  link.inputs.push_back(VBOXC_RUNTIME_LIBRARY);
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
  auto objects = objectFiles(*compiled);
  if (!objects)
    return objects.takeError();
  for (llvm::SmallVector<char, 0> &object : *objects)
    if (llvm::Error error = (*jit)->addObject(std::make_unique<llvm::SmallVectorMemoryBuffer>(
            std::move(object), "vboxc-scene", /*RequiresNullTerminator=*/false)))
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
