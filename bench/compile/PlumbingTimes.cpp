// PlumbingTimes: medians of the codegen plumbing's costs on the SpringKernel fixture (issue 4
// item 1): bitcode to a callable JIT function, O3, object emission, and the link. Reported in
// docs/compiler.md; a benchmark, not a test.
#include "codegen/BitcodeLoader.h"
#include "codegen/ConstantBinding.h"
#include "codegen/ExecutableLinker.h"
#include "codegen/JitSession.h"
#include "codegen/ObjectEmitter.h"
#include "codegen/Optimizer.h"
#include "codegen/TargetSelection.h"
#include "fixture/SpringKernel.h"
#include "vboxc/bitcode/spring_fixture.h"

#include <llvm/IR/IRBuilder.h>
#include <llvm/Support/FileSystem.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

using namespace vbox::codegen;

namespace {

template <typename T> T orDie(llvm::Expected<T> value) {
  if (!value) {
    std::fprintf(stderr, "error: %s\n", llvm::toString(value.takeError()).c_str());
    std::exit(1);
  }
  return std::move(*value);
}

void orDie(llvm::Error error) {
  if (error) {
    std::fprintf(stderr, "error: %s\n", llvm::toString(std::move(error)).c_str());
    std::exit(1);
  }
}

double medianMs(int repeats, const std::function<void()> &work) {
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

/// The fixture bound and specialised, plus a `main` calling it, not yet optimised.
std::unique_ptr<llvm::Module> scene(llvm::LLVMContext &context, bool withMain) {
  auto module = orDie(loadBitcode(context, vbox::bitcode::spring_fixture(), "spring_fixture"));
  const SpringConfig config{1234.5, 0.75, 1, 0};
  auto *bound = bindConstantGlobal(*module, "spring_config",
                                   {reinterpret_cast<const std::uint8_t *>(&config), sizeof config}, 8);
  orDie(defineSpecialisedEntry(*module, "fixture_spring_chunk", *bound, "spring_specialised"));
  if (withMain) {
    auto *i32 = llvm::Type::getInt32Ty(context);
    auto *main = llvm::Function::Create(llvm::FunctionType::get(i32, false),
                                        llvm::GlobalValue::ExternalLinkage, "main", *module);
    llvm::IRBuilder<> builder(llvm::BasicBlock::Create(context, "entry", main));
    builder.CreateRet(llvm::ConstantInt::get(i32, 0));
  }
  internaliseAllBut(*module, {"spring_specialised", "main"});
  return module;
}

} // namespace

int main() {
  constexpr int repeats = 21;
  const TargetChoice host = orDie(chooseTarget(""));
  auto machine = orDie(createTargetMachine(host));

  const double load = medianMs(repeats, [&] {
    llvm::LLVMContext context;
    scene(context, false);
  });
  const double optimise = medianMs(repeats, [&] {
    llvm::LLVMContext context;
    auto module = scene(context, false);
    retargetModule(*module, *machine);
    optimiseModule(*module, *machine, OptLevel::O3);
  });
  const double jit = medianMs(repeats, [&] {
    auto context = std::make_unique<llvm::LLVMContext>();
    auto module = scene(*context, false);
    retargetModule(*module, *machine);
    optimiseModule(*module, *machine, OptLevel::O3);
    auto session = orDie(JitSession::create(host));
    orDie(session->addModule(std::move(context), std::move(module)));
    orDie(session->lookup("spring_specialised"));
  });

  llvm::SmallString<128> dir;
  if (llvm::sys::fs::createUniqueDirectory("vboxc-bench", dir))
    return 1;
  const std::string object = std::string(dir) + "/scene.o";
  const double emit = medianMs(repeats, [&] {
    llvm::LLVMContext context;
    auto module = scene(context, true);
    retargetModule(*module, *machine);
    optimiseModule(*module, *machine, OptLevel::O3);
    orDie(emitObjectFile(*module, *machine, object));
  });
  const double link = medianMs(repeats, [&] {
    orDie(linkExecutable({std::string(dir) + "/scene", {object}, {}}));
  });
  llvm::sys::fs::remove_directories(dir);

  std::printf("codegen plumbing, SpringKernel fixture, cpu %s, median of %d (ms)\n",
              host.cpu.c_str(), repeats);
  std::printf("  load bitcode + bind:                 %7.2f\n", load);
  std::printf("  ... + O3:                            %7.2f\n", optimise);
  std::printf("  ... + O3 + JIT to callable:          %7.2f\n", jit);
  std::printf("  ... + O3 + object emission:          %7.2f\n", emit);
  std::printf("  link (c++ -fopenmp --gc-sections):   %7.2f\n", link);
  return 0;
}
