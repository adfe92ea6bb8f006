// splitOffKernels (codegen/KernelPartition.cpp): each step kernel goes to a part of its own with
// copies of the internal functions and constants it uses; the rest keeps everything else and
// declares the kernels; a kernel that uses a mutable global is not split off.
#include "codegen/KernelPartition.h"

#include <gtest/gtest.h>
#include <llvm/AsmParser/Parser.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/raw_ostream.h>

namespace vbox::codegen {
namespace {

// Two kernels sharing an internal helper and a constant table, and a support function that
// uses the helper too and takes the kernels' addresses.
constexpr const char *kScene = R"(
@table = internal constant [2 x double] [double 1.0, double 2.0]
@counter = internal global i32 0

define internal double @helper(double %x) {
  %p = getelementptr [2 x double], ptr @table, i64 0, i64 1
  %t = load double, ptr %p
  %y = fmul double %x, %t
  ret double %y
}

define internal void @vboxc_forces_0(ptr %v) {
  %x = load double, ptr %v
  %y = call double @helper(double %x)
  store double %y, ptr %v
  ret void
}

define internal void @vboxc_integrate_0(ptr %v) {
  %x = load double, ptr %v
  %y = call double @sqrt(double %x)
  store double %y, ptr %v
  ret void
}

declare double @sqrt(double)

define i32 @main() {
  %k = alloca [2 x ptr]
  store ptr @vboxc_forces_0, ptr %k
  %second = getelementptr ptr, ptr %k, i64 1
  store ptr @vboxc_integrate_0, ptr %second
  %y = call double @helper(double 3.0)
  %n = load i32, ptr @counter
  ret i32 %n
}
)";

std::unique_ptr<llvm::Module> parse(const std::string &text, llvm::LLVMContext &context) {
  llvm::SMDiagnostic error;
  auto module = llvm::parseAssemblyString(text, error, context);
  EXPECT_TRUE(module) << error.getMessage().str();
  return module;
}

bool valid(const llvm::Module &module) {
  std::string problems;
  llvm::raw_string_ostream out(problems);
  const bool broken = llvm::verifyModule(module, &out);
  EXPECT_FALSE(broken) << problems;
  return !broken;
}

TEST(KernelPartition, EachKernelGetsAPartWithWhatItUses) {
  llvm::LLVMContext context;
  auto scene = parse(kScene, context);
  ASSERT_TRUE(scene);
  auto parts = splitOffKernels(*scene);
  ASSERT_TRUE(static_cast<bool>(parts)) << llvm::toString(parts.takeError());
  ASSERT_EQ(parts->size(), 2u);

  const llvm::Module &forces = *(*parts)[0].module;
  ASSERT_TRUE(valid(forces));
  const llvm::Function *kernel = forces.getFunction("vboxc_forces_0");
  ASSERT_TRUE(kernel && !kernel->isDeclaration());
  EXPECT_TRUE(kernel->hasExternalLinkage());
  const llvm::Function *helper = forces.getFunction("helper");
  ASSERT_TRUE(helper && !helper->isDeclaration());
  EXPECT_TRUE(helper->hasInternalLinkage());
  const llvm::GlobalVariable *table = forces.getGlobalVariable("table", true);
  ASSERT_TRUE(table && table->hasInitializer());
  EXPECT_FALSE(forces.getFunction("main"));
  EXPECT_FALSE(forces.getFunction("vboxc_integrate_0"));
  EXPECT_FALSE(forces.getGlobalVariable("counter", true));

  const llvm::Module &integrate = *(*parts)[1].module;
  ASSERT_TRUE(valid(integrate));
  ASSERT_TRUE(integrate.getFunction("vboxc_integrate_0"));
  EXPECT_FALSE(integrate.getFunction("vboxc_integrate_0")->isDeclaration());
  ASSERT_TRUE(integrate.getFunction("sqrt"));
  EXPECT_TRUE(integrate.getFunction("sqrt")->isDeclaration());
  EXPECT_FALSE(integrate.getFunction("helper"));

  // The rest: main, the helper it calls, and the kernels as external declarations.
  ASSERT_TRUE(valid(*scene));
  for (const char *name : {"vboxc_forces_0", "vboxc_integrate_0"}) {
    const llvm::Function *declared = scene->getFunction(name);
    ASSERT_TRUE(declared) << name;
    EXPECT_TRUE(declared->isDeclaration()) << name;
    EXPECT_TRUE(declared->hasExternalLinkage()) << name;
  }
  EXPECT_FALSE(scene->getFunction("helper")->isDeclaration());
  EXPECT_FALSE(scene->getFunction("main")->isDeclaration());
  // Each part has a context of its own.
  EXPECT_NE(&forces.getContext(), &context);
  EXPECT_NE(&forces.getContext(), &integrate.getContext());
}

TEST(KernelPartition, AKernelWritingAGlobalIsNotSplitOff) {
  llvm::LLVMContext context;
  std::string text = kScene;
  text.replace(text.find("  %y = call double @sqrt(double %x)"), 0, "  store i32 1, ptr @counter\n");
  auto scene = parse(text, context);
  ASSERT_TRUE(scene);
  auto parts = splitOffKernels(*scene);
  ASSERT_TRUE(static_cast<bool>(parts)) << llvm::toString(parts.takeError());
  EXPECT_TRUE(parts->empty());
  EXPECT_FALSE(scene->getFunction("vboxc_forces_0")->isDeclaration());
  EXPECT_FALSE(scene->getFunction("vboxc_integrate_0")->isDeclaration());
}

} // namespace
} // namespace vbox::codegen
