// Tests of the codegen plumbing (issue 4 item 1) on the SpringKernel fixture: embedded
// bitcode, constant binding, O3 for a chosen CPU, ORC JIT, object emission and linking.
#include "codegen/BitcodeLoader.h"
#include "codegen/ConstantBinding.h"
#include "codegen/ExecutableLinker.h"
#include "codegen/JitSession.h"
#include "codegen/ObjectEmitter.h"
#include "codegen/Optimizer.h"
#include "codegen/TargetSelection.h"
#include "fixture/SpringKernel.h"
#include "vboxc/bitcode/spring_fixture.h"

#include <gtest/gtest.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/Program.h>
#include <llvm/Support/raw_ostream.h>

#include <cstddef>
#include <cstring>
#include <vector>

namespace vbox::codegen {
namespace {

constexpr const char *kEntry = "spring_specialised";

std::string irText(const llvm::Module &module) {
  std::string text;
  llvm::raw_string_ostream out(text);
  module.print(out, nullptr);
  return text;
}

template <typename T> T unwrap(llvm::Expected<T> value) {
  if (!value) {
    ADD_FAILURE() << llvm::toString(value.takeError());
    std::abort();
  }
  return std::move(*value);
}

void check(llvm::Error error) {
  if (error)
    FAIL() << llvm::toString(std::move(error));
}

/// The fixture bitcode bound to `config`, internalised except its entry, retargeted, optimised.
std::unique_ptr<llvm::Module> specialisedSpring(llvm::LLVMContext &context,
                                                const SpringConfig &config,
                                                llvm::TargetMachine &machine, OptLevel level) {
  auto module = unwrap(loadBitcode(context, bitcode::spring_fixture(), "spring_fixture"));
  const auto *bytes = reinterpret_cast<const std::uint8_t *>(&config);
  llvm::GlobalVariable *bound = bindConstantGlobal(
      *module, "spring_config", {bytes, sizeof config}, alignof(SpringConfig));
  unwrap(defineSpecialisedEntry(*module, "fixture_spring_chunk", *bound, kEntry));
  internaliseAllBut(*module, {kEntry});
  retargetModule(*module, machine);
  optimiseModule(*module, machine, level);
  EXPECT_FALSE(llvm::verifyModule(*module, &llvm::errs()));
  return module;
}

std::unique_ptr<llvm::TargetMachine> machineFor(const std::string &cpu) {
  return unwrap(createTargetMachine(unwrap(chooseTarget(cpu))));
}

struct Particles {
  std::vector<double> position, velocity, force;
  explicit Particles(std::size_t n) : position(n), velocity(n), force(n, 0.0) {
    for (std::size_t i = 0; i < n; ++i) {
      position[i] = 0.1 * (static_cast<double>(i % 17) - 8.5) + 1e-3 * static_cast<double>(i);
      velocity[i] = 0.37 * (static_cast<double>(i % 11) - 5.0) + 0.013;
    }
  }
  SpringView view() { return {position.data(), velocity.data(), force.data(), position.size()}; }
};

const SpringConfig kLinear{1234.5, 0.0, 0, 0};
const SpringConfig kDamped{1234.5, 0.75, 1, 0};

TEST(EmbeddedBitcode, LoadsTheFixtureKernel) {
  llvm::LLVMContext context;
  auto module = unwrap(loadBitcode(context, bitcode::spring_fixture(), "spring_fixture"));
  llvm::Function *chunk = module->getFunction("fixture_spring_chunk");
  ASSERT_NE(chunk, nullptr);
  EXPECT_FALSE(chunk->isDeclaration());
  EXPECT_EQ(chunk->getFnAttribute("target-cpu").getValueAsString(), "x86-64");
}

TEST(EmbeddedBitcode, RejectsBytesThatAreNotBitcode) {
  llvm::LLVMContext context;
  auto module = loadBitcode(context, "not bitcode at all", "junk");
  ASSERT_FALSE(module);
  EXPECT_NE(llvm::toString(module.takeError()).find("cannot read embedded bitcode 'junk'"),
            std::string::npos);
}

TEST(Specialisation, AbsentFeatureLeavesNoCodeAndConstantsAreLiterals) {
  llvm::LLVMContext context;
  auto machine = machineFor("x86-64-v3");
  const std::string ir = irText(*specialisedSpring(context, kLinear, *machine, OptLevel::O3));
  EXPECT_EQ(ir.find("sqrt"), std::string::npos) << ir;
  EXPECT_EQ(ir.find("@fixture_spring_chunk("), std::string::npos) << "generic body survived";
  EXPECT_EQ(ir.find("spring_config"), std::string::npos) << "config still loaded at run time";
  EXPECT_NE(ir.find("-1.234500e+03"), std::string::npos) << "stiffness is not a literal";
  EXPECT_NE(ir.find("define void @spring_specialised"), std::string::npos);
}

TEST(Specialisation, PresentFeatureIsKept) {
  llvm::LLVMContext context;
  auto machine = machineFor("x86-64-v3");
  const std::string ir = irText(*specialisedSpring(context, kDamped, *machine, OptLevel::O3));
  EXPECT_NE(ir.find("llvm.sqrt"), std::string::npos) << ir;
}

TEST(Specialisation, VectorWidthFollowsTheTargetCpu) {
  llvm::LLVMContext context;
  auto avx512 = machineFor("skylake-avx512");
  auto generic = machineFor("x86-64");
  const std::string wide = irText(*specialisedSpring(context, kLinear, *avx512, OptLevel::O3));
  const std::string narrow = irText(*specialisedSpring(context, kLinear, *generic, OptLevel::O3));
  EXPECT_NE(wide.find("\"target-cpu\"=\"skylake-avx512\""), std::string::npos);
  EXPECT_NE(narrow.find("<2 x double>"), std::string::npos) << narrow;
  EXPECT_EQ(narrow.find("<8 x double>"), std::string::npos);
  EXPECT_EQ(wide.find("<2 x double>"), std::string::npos) << wide;
}

TEST(Specialisation, O0InlinesButDoesNotVectorise) {
  llvm::LLVMContext context;
  auto machine = machineFor("skylake-avx512");
  const std::string ir = irText(*specialisedSpring(context, kLinear, *machine, OptLevel::O0));
  EXPECT_EQ(ir.find(" x double>"), std::string::npos) << ir;
  EXPECT_NE(ir.find("fmul double"), std::string::npos) << ir;
}

/// The fixture with only `fields` fixed; the rest read from the caller's config.
std::unique_ptr<llvm::Module> fieldBoundSpring(llvm::LLVMContext &context,
                                               const std::vector<ConstantField> &fields,
                                               llvm::TargetMachine &machine,
                                               const std::vector<MaskedField> &masked = {}) {
  auto module = unwrap(loadBitcode(context, bitcode::spring_fixture(), "spring_fixture"));
  unwrap(defineFieldBoundEntry(*module, "fixture_spring_chunk", sizeof(SpringConfig),
                               alignof(SpringConfig), fields, masked, kEntry));
  internaliseAllBut(*module, {kEntry});
  retargetModule(*module, machine);
  optimiseModule(*module, machine, OptLevel::O3);
  EXPECT_FALSE(llvm::verifyModule(*module, &llvm::errs()));
  return module;
}

TEST(FieldBinding, FixedFlagFoldsWhileOtherFieldsStayRunTime) {
  llvm::LLVMContext context;
  auto machine = machineFor("x86-64-v3");
  const std::string linear = irText(
      *fieldBoundSpring(context, {fieldOf(kLinear, kLinear.useDamping)}, *machine));
  EXPECT_EQ(linear.find("sqrt"), std::string::npos) << linear;
  EXPECT_EQ(linear.find("load i32"), std::string::npos) << "flag still read: " << linear;
  EXPECT_NE(linear.find("load double, ptr %0"), std::string::npos) << "stiffness not read: " << linear;

  const std::string stiff = irText(*fieldBoundSpring(
      context, {fieldOf(kLinear, kLinear.useDamping), fieldOf(kLinear, kLinear.stiffness)},
      *machine));
  EXPECT_NE(stiff.find("-1.234500e+03"), std::string::npos) << stiff;
  EXPECT_EQ(stiff.find("load double, ptr %0"), std::string::npos) << stiff;
}

TEST(FieldBinding, ClearedFlagBitsFoldAway) {
  llvm::LLVMContext context;
  auto machine = machineFor("x86-64-v3");
  const MaskedField noDamping{offsetof(SpringConfig, useDamping), 4, 0xffffffffu, 0};
  const std::string ir = irText(*fieldBoundSpring(context, {}, *machine, {noDamping}));
  EXPECT_EQ(ir.find("sqrt"), std::string::npos) << ir;
  const MaskedField otherBit{offsetof(SpringConfig, useDamping), 4, 2, 0};
  EXPECT_NE(irText(*fieldBoundSpring(context, {}, *machine, {otherBit})).find("llvm.sqrt"),
            std::string::npos);
}

TEST(FieldBinding, RejectsAFieldOutsideTheConfig) {
  llvm::LLVMContext context;
  auto module = unwrap(loadBitcode(context, bitcode::spring_fixture(), "spring_fixture"));
  auto entry = defineFieldBoundEntry(*module, "fixture_spring_chunk", sizeof(SpringConfig), 8,
                                     {{sizeof(SpringConfig) - 4, {0, 0, 0, 0, 0, 0, 0, 0}}}, {}, kEntry);
  ASSERT_FALSE(entry);
  EXPECT_NE(llvm::toString(entry.takeError()).find("overruns"), std::string::npos);
}

TEST(FieldBinding, JitMatchesTheNativeReferenceWithRunTimeFields) {
  const TargetChoice host = unwrap(chooseTarget(""));
  auto machine = unwrap(createTargetMachine(host));
  auto context = std::make_unique<llvm::LLVMContext>();
  auto module = fieldBoundSpring(*context, {fieldOf(kDamped, kDamped.useDamping)}, *machine);
  auto jit = unwrap(JitSession::create(host));
  check(jit->addModule(std::move(context), std::move(module)));
  auto *entry = reinterpret_cast<void (*)(const SpringConfig *, SpringView *, std::uint64_t,
                                          std::uint64_t)>(unwrap(jit->lookup(kEntry)));
  const SpringConfig runTime{777.25, 0.5, 1, 0};
  Particles native(257), jitted(257);
  SpringView nativeView = native.view(), jittedView = jitted.view();
  fixture_spring_chunk(&runTime, &nativeView, 0, nativeView.count);
  entry(&runTime, &jittedView, 0, jittedView.count);
  EXPECT_EQ(std::memcmp(native.force.data(), jitted.force.data(), native.force.size() * sizeof(double)), 0);
}

TEST(Target, RejectsAnUnknownCpu) {
  auto choice = chooseTarget("pentium-9000");
  ASSERT_FALSE(choice);
  EXPECT_NE(llvm::toString(choice.takeError()).find("unknown target CPU 'pentium-9000'"),
            std::string::npos);
}

TEST(Target, VectorisesAt512BitsWhereTheCpuHasAvx512) {
  for (const auto &[cpu, wide] : {std::pair{"skylake-avx512", true}, std::pair{"x86-64-v3", false}}) {
    auto machine = unwrap(createTargetMachine(unwrap(chooseTarget(cpu))));
    llvm::LLVMContext context;
    llvm::Module module("width", context);
    auto *type = llvm::FunctionType::get(llvm::Type::getVoidTy(context), false);
    auto *function = llvm::Function::Create(type, llvm::GlobalValue::ExternalLinkage, "f", module);
    llvm::IRBuilder<>(llvm::BasicBlock::Create(context, "entry", function)).CreateRetVoid();
    retargetModule(module, *machine);
    EXPECT_EQ(function->getFnAttribute("prefer-vector-width").getValueAsString(),
              wide ? "512" : "")
        << cpu;
  }
}

/// JIT-compiles the specialised fixture for the host and runs it over `particles`.
void runJitted(const SpringConfig &config, Particles &particles) {
  const TargetChoice host = unwrap(chooseTarget(""));
  auto machine = unwrap(createTargetMachine(host));
  auto context = std::make_unique<llvm::LLVMContext>();
  auto module = specialisedSpring(*context, config, *machine, OptLevel::O3);
  auto jit = unwrap(JitSession::create(host));
  check(jit->addModule(std::move(context), std::move(module)));
  auto *entry = reinterpret_cast<void (*)(SpringView *, std::uint64_t, std::uint64_t)>(
      unwrap(jit->lookup(kEntry)));
  SpringView view = particles.view();
  entry(&view, 0, view.count);
}

TEST(Jit, MatchesTheNativeReferenceBitForBit) {
  for (const SpringConfig &config : {kLinear, kDamped}) {
    Particles native(1003), jitted(1003);
    SpringView view = native.view();
    fixture_spring_chunk(&config, &view, 0, view.count);
    runJitted(config, jitted);
    EXPECT_EQ(std::memcmp(native.force.data(), jitted.force.data(),
                          native.force.size() * sizeof(double)),
              0)
        << "useDamping " << config.useDamping;
    EXPECT_NE(jitted.force[5], 0.0);
  }
}

extern "C" std::uint64_t fixture_host_triple(std::uint64_t value) { return 3 * value; }

TEST(Jit, CallsARegisteredHostFunction) {
  const TargetChoice host = unwrap(chooseTarget(""));
  auto context = std::make_unique<llvm::LLVMContext>();
  auto module = std::make_unique<llvm::Module>("host_call", *context);
  auto *i64 = llvm::Type::getInt64Ty(*context);
  auto *type = llvm::FunctionType::get(i64, {i64}, false);
  llvm::FunctionCallee callee = module->getOrInsertFunction("fixture_host_triple", type);
  auto *caller = llvm::Function::Create(type, llvm::GlobalValue::ExternalLinkage, "caller", *module);
  llvm::IRBuilder<> builder(llvm::BasicBlock::Create(*context, "entry", caller));
  builder.CreateRet(builder.CreateAdd(builder.CreateCall(callee, {caller->getArg(0)}),
                                      llvm::ConstantInt::get(i64, 1)));

  auto jit = unwrap(JitSession::create(host));
  check(jit->defineHostSymbols(
      {{"fixture_host_triple", reinterpret_cast<const void *>(&fixture_host_triple)}}));
  check(jit->addModule(std::move(context), std::move(module)));
  auto *function = reinterpret_cast<std::uint64_t (*)(std::uint64_t)>(unwrap(jit->lookup("caller")));
  EXPECT_EQ(function(14), 43u);
}

TEST(Jit, ReportsAMissingSymbolAsAnError) {
  auto jit = unwrap(JitSession::create(unwrap(chooseTarget(""))));
  auto address = jit->lookup("vbox_no_such_function");
  ASSERT_FALSE(address);
  EXPECT_NE(llvm::toString(address.takeError()).find("vbox_no_such_function"), std::string::npos);
}

/// Adds `int main()` that runs the specialised entry over `particles` (copied into globals)
/// and calls fixture_report(i, force[i]) for each particle.
void addReportingMain(llvm::Module &module, Particles &particles) {
  auto &context = module.getContext();
  auto *f64 = llvm::Type::getDoubleTy(context);
  auto *i64 = llvm::Type::getInt64Ty(context);
  auto *ptr = llvm::PointerType::get(context, 0);
  const std::size_t n = particles.position.size();
  auto *arrayType = llvm::ArrayType::get(f64, n);
  auto array = [&](const char *name, const std::vector<double> &values, bool constant) {
    return new llvm::GlobalVariable(module, arrayType, constant, llvm::GlobalValue::InternalLinkage,
                                    llvm::ConstantDataArray::get(context, llvm::ArrayRef(values)),
                                    name);
  };
  auto *position = array("position", particles.position, true);
  auto *velocity = array("velocity", particles.velocity, true);
  auto *force = array("force", particles.force, false);
  auto *viewType = llvm::StructType::get(context, {ptr, ptr, ptr, i64});
  auto *view = new llvm::GlobalVariable(
      module, viewType, false, llvm::GlobalValue::InternalLinkage,
      llvm::ConstantStruct::get(viewType, {position, velocity, force, llvm::ConstantInt::get(i64, n)}),
      "view");

  auto *mainType = llvm::FunctionType::get(llvm::Type::getInt32Ty(context), false);
  auto *main = llvm::Function::Create(mainType, llvm::GlobalValue::ExternalLinkage, "main", module);
  llvm::IRBuilder<> builder(llvm::BasicBlock::Create(context, "entry", main));
  builder.CreateCall(module.getFunction(kEntry),
                     {view, llvm::ConstantInt::get(i64, 0), llvm::ConstantInt::get(i64, n)});
  llvm::FunctionCallee report = module.getOrInsertFunction(
      "fixture_report", llvm::FunctionType::get(llvm::Type::getVoidTy(context), {i64, f64}, false));
  for (std::size_t i = 0; i < n; ++i) {
    llvm::Value *slot = builder.CreateConstInBoundsGEP2_64(arrayType, force, 0, i);
    builder.CreateCall(report, {llvm::ConstantInt::get(i64, i), builder.CreateLoad(f64, slot)});
  }
  builder.CreateRet(llvm::ConstantInt::get(llvm::Type::getInt32Ty(context), 0));
}

std::string tempDir() {
  llvm::SmallString<128> dir;
  EXPECT_FALSE(llvm::sys::fs::createUniqueDirectory("vboxc-codegen-test", dir));
  return std::string(dir);
}

/// Runs `program` and returns its stdout (empty on failure, with a test failure).
std::string runProgram(const std::string &program, const std::string &dir) {
  const std::string out = dir + "/stdout.txt";
  std::optional<llvm::StringRef> redirects[] = {std::nullopt, llvm::StringRef(out), std::nullopt};
  llvm::StringRef argv[] = {program};
  std::string error;
  const int status = llvm::sys::ExecuteAndWait(program, argv, std::nullopt, redirects, 0, 0, &error);
  EXPECT_EQ(status, 0) << error;
  auto text = llvm::MemoryBuffer::getFile(out);
  return text ? (*text)->getBuffer().str() : std::string();
}

TEST(ObjectAndLink, LinkedProgramMatchesTheNativeReference) {
  const std::string dir = tempDir();
  Particles particles(12);
  const TargetChoice host = unwrap(chooseTarget(""));
  auto machine = unwrap(createTargetMachine(host));
  llvm::LLVMContext context;
  auto module = unwrap(loadBitcode(context, bitcode::spring_fixture(), "spring_fixture"));
  const auto *bytes = reinterpret_cast<const std::uint8_t *>(&kDamped);
  auto *bound = bindConstantGlobal(*module, "spring_config", {bytes, sizeof kDamped}, 8);
  unwrap(defineSpecialisedEntry(*module, "fixture_spring_chunk", *bound, kEntry));
  addReportingMain(*module, particles);
  internaliseAllBut(*module, {"main"});
  retargetModule(*module, *machine);
  optimiseModule(*module, *machine, OptLevel::O3);
  ASSERT_FALSE(llvm::verifyModule(*module, &llvm::errs()));

  const std::string object = dir + "/spring.o";
  const std::string program = dir + "/spring";
  check(emitObjectFile(*module, *machine, object));
  check(linkExecutable({program, {object, VBOXC_FIXTURE_HOST_LIB}, {}}));

  std::string expected;
  SpringView view = particles.view();
  fixture_spring_chunk(&kDamped, &view, 0, view.count);
  char line[64];
  for (std::size_t i = 0; i < particles.force.size(); ++i) {
    std::snprintf(line, sizeof line, "%zu %a\n", i, particles.force[i]);
    expected += line;
  }
  EXPECT_EQ(runProgram(program, dir), expected);
  llvm::sys::fs::remove_directories(dir);
}

TEST(ObjectAndLink, AFailedLinkReportsTheLinkersMessage) {
  const std::string dir = tempDir();
  const TargetChoice host = unwrap(chooseTarget(""));
  auto machine = unwrap(createTargetMachine(host));
  llvm::LLVMContext context;
  llvm::Module module("undefined", context);
  auto *mainType = llvm::FunctionType::get(llvm::Type::getInt32Ty(context), false);
  auto *main = llvm::Function::Create(mainType, llvm::GlobalValue::ExternalLinkage, "main", module);
  llvm::IRBuilder<> builder(llvm::BasicBlock::Create(context, "entry", main));
  builder.CreateRet(builder.CreateCall(module.getOrInsertFunction("vbox_not_in_any_library", mainType)));
  retargetModule(module, *machine);
  const std::string object = dir + "/undefined.o";
  check(emitObjectFile(module, *machine, object));
  llvm::Error error = linkExecutable({dir + "/undefined", {object}, {}});
  ASSERT_TRUE(static_cast<bool>(error));
  const std::string message = llvm::toString(std::move(error));
  EXPECT_NE(message.find("vbox_not_in_any_library"), std::string::npos) << message;
  llvm::sys::fs::remove_directories(dir);
}

} // namespace
} // namespace vbox::codegen
