// LowerScene: Scene IR -> LLVM module (ARCHITECTURE.md §1-§2). The module holds the engine's
// kernel bitcode and the scene support bitcode; `main` performs the ops in order, one support
// call each with literal arguments, and every run phase gets step kernels bound to what the
// phase's analyses proved (the feature word, uniform material and gravity as literals).
#include "codegen/LowerScene.h"

#include "codegen/BitcodeLoader.h"
#include "codegen/ConstantBinding.h"
#include "support/SceneSupport.h"
#include "vboxc/bitcode/scene_support.h"
#include "vboxc/bitcode/vboxrt_kernels.h"

#include <llvm/IR/IRBuilder.h>
#include <llvm/Linker/Linker.h>
#include <llvm/Support/FileSystem.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <type_traits>

namespace vbox::codegen {
namespace {

using ir::Issue;

/// Every VBOX_UNIFORM_* bit: the material is uniform.
constexpr std::uint32_t kAllMaterialFields = (VBOX_UNIFORM_MODEL << 1) - 1;
/// The feature bits of both bond kinds.
constexpr std::uint32_t kBondFeatures = VBOX_FEAT_CONTACT_BONDS | VBOX_FEAT_ELASTIC_BONDS;

/// The step-kernel assumptions of one run phase; equal plans share their kernels.
struct KernelPlan {
  std::uint32_t offFeatures = 0;
  std::uint32_t uniformFields = 0; // VBOX_UNIFORM_* bits of the fields with one value
  vbox_material material{};        // those fields' values, the others 0
  bool gravityBound = false; // false after RES: the checkpoint's gravity is a run-time value
  double gx = 0, gy = 0;
  bool operator<(const KernelPlan &o) const {
    auto key = [](const KernelPlan &p) {
      return std::tuple(p.offFeatures, p.uniformFields, p.material.fric, p.material.damp, p.material.kn,
                        p.material.ks, p.material.shear, p.material.poiss, p.material.model,
                        p.gravityBound, p.gx, p.gy);
    };
    return key(*this) < key(o);
  }
};

/// The kernel feature bits a feature set certainly does not use.
std::uint32_t absentFeatures(const ir::FeatureSet &f) {
  std::uint32_t bits = 0;
  auto off = [&](bool absent, std::uint32_t bit) {
    if (absent)
      bits |= bit;
  };
  off(!f.linear, VBOX_FEAT_LINEAR);
  off(!f.hertz, VBOX_FEAT_HERTZ);
  off(!f.contactBonds, VBOX_FEAT_CONTACT_BONDS);
  off(!f.parallelBonds, VBOX_FEAT_ELASTIC_BONDS);
  off(f.walls == 0, VBOX_FEAT_WALLS);
  off(!f.damping, VBOX_FEAT_DAMPING);
  off(!f.gravity, VBOX_FEAT_GRAVITY);
  off(!f.fixedParticles, VBOX_FEAT_FIXITIES);
  return bits;
}

/// What a phase's feature set and material table let the kernels assume.
KernelPlan planFor(const ir::Phase &phase) {
  const ir::FeatureSet &f = phase.features;
  KernelPlan plan;
  plan.offFeatures = absentFeatures(f);

  // Each parameter the kernels read per particle that has one value becomes a literal (a
  // parameter never set holds the engine's default 0, linear model, on every particle); the
  // others stay per-particle loads. After RES the values are the checkpoint's as vboxc read
  // it (varying when it could not).
  const ir::MaterialTable &m = phase.materials;
  auto field = [&](ir::MaterialParam p, std::uint32_t bit, double &out) {
    const ir::ParamState &state = m[p];
    if (state.kind == ir::ParamState::Varying)
      return;
    out = state.kind == ir::ParamState::Uniform ? state.value : 0.0;
    plan.uniformFields |= bit;
  };
  double model = 0;
  field(ir::MaterialParam::Fric, VBOX_UNIFORM_FRIC, plan.material.fric);
  field(ir::MaterialParam::Damp, VBOX_UNIFORM_DAMP, plan.material.damp);
  field(ir::MaterialParam::Kn, VBOX_UNIFORM_KN, plan.material.kn);
  field(ir::MaterialParam::Ks, VBOX_UNIFORM_KS, plan.material.ks);
  field(ir::MaterialParam::Shear, VBOX_UNIFORM_SHEAR, plan.material.shear);
  field(ir::MaterialParam::Poiss, VBOX_UNIFORM_POISS, plan.material.poiss);
  field(ir::MaterialParam::Model, VBOX_UNIFORM_MODEL, model);
  plan.material.model = model != 0 ? VBOX_MODEL_HERTZ : VBOX_MODEL_LINEAR;
  plan.gravityBound = phase.gravityKnown;
  if (plan.gravityBound) {
    plan.gx = phase.gx;
    plan.gy = phase.gy;
  }
  return plan;
}

class Lowering {
public:
  Lowering(const ir::Scene &scene, llvm::LLVMContext &context, const LowerOptions &options,
           std::vector<Issue> &issues)
      : scene_(scene), context_(context), options_(options), issues_(issues), builder_(context) {}

  std::unique_ptr<llvm::Module> run() {
    auto kernels = loadBitcode(context_, bitcode::vboxrt_kernels(), "vboxrt_kernels");
    auto support = kernels ? loadBitcode(context_, bitcode::scene_support(), "scene_support")
                           : llvm::Expected<std::unique_ptr<llvm::Module>>(kernels.takeError());
    if (!kernels || !support) {
      error({}, llvm::toString(kernels ? support.takeError() : kernels.takeError()));
      return nullptr;
    }
    module_ = std::move(*kernels);
    module_->setModuleIdentifier(scene_.name);
    // Both are generic x86-64 bitcode; retargetModule sets the real target after linking.
    (*support)->setTargetTriple(module_->getTargetTriple());
    (*support)->setDataLayout(module_->getDataLayout());
    if (llvm::Linker::linkModules(*module_, std::move(*support))) {
      error({}, "cannot link the scene support bitcode into the kernels");
      return nullptr;
    }
    defineMain();
    if (ir::hasErrors(issues_))
      return nullptr;
    return std::move(module_);
  }

private:
  void error(ir::Location loc, std::string message) {
    issues_.push_back({Issue::Error, loc, std::move(message)});
  }

  // ---- types and constants

  llvm::Type *f64() { return builder_.getDoubleTy(); }
  llvm::Type *i32() { return builder_.getInt32Ty(); }
  llvm::PointerType *ptr() { return builder_.getPtrTy(); }

  /// vboxc_term of SceneSupport.h.
  llvm::StructType *termType() {
    if (!termType_)
      termType_ = llvm::StructType::get(
          context_, {i32(), i32(), i32(), i32(), f64(), f64(), f64(), f64(),
                     llvm::ArrayType::get(f64(), 4), llvm::ArrayType::get(f64(), 4), f64(),
                     f64(), f64(), f64(), i32(), i32()});
    return termType_;
  }
  /// vbox_material of vboxrt.h.
  llvm::StructType *materialType() {
    return llvm::StructType::get(context_, {f64(), f64(), f64(), f64(), f64(), f64(), f64(), i32()});
  }
  /// vboxc_kernel_plan of SceneSupport.h.
  llvm::StructType *planType() {
    return llvm::StructType::get(context_, {i32(), i32(), f64(), f64(), f64(), f64(), f64(), f64(),
                                            i32(), i32(), f64(), f64(), ptr(), ptr(), ptr()});
  }
  llvm::Constant *f(double v) { return llvm::ConstantFP::get(f64(), v); }
  llvm::Constant *n(std::int64_t v) { return llvm::ConstantInt::get(i32(), v); }

  llvm::GlobalVariable *global(llvm::Constant *init, const char *name, bool constant = true) {
    auto *g = new llvm::GlobalVariable(*module_, init->getType(), constant,
                                       llvm::GlobalValue::PrivateLinkage, init, name);
    g->setAlignment(llvm::Align(8));
    return g;
  }

  // ---- calls into the support code

  /// Calls support function `name`, converting plain numbers to its parameter types, and
  /// branches to the exit block when it returns non-zero.
  void op(const char *name, std::vector<llvm::Value *> args) {
    llvm::Function *callee = module_->getFunction(name);
    assert(callee && "scene support function missing from its bitcode");
    llvm::FunctionType *type = callee->getFunctionType();
    assert(type->getNumParams() == args.size() + 2 && "support call arity");
    std::vector<llvm::Value *> all{program_, llvm::ConstantInt::get(type->getParamType(1), line_)};
    for (std::size_t i = 0; i < args.size(); ++i)
      all.push_back(coerce(args[i], type->getParamType(i + 2)));
    llvm::Value *status = builder_.CreateCall(callee, all);
    llvm::BasicBlock *next = llvm::BasicBlock::Create(context_, "", main_);
    exitStatus_->addIncoming(status, builder_.GetInsertBlock());
    builder_.CreateCondBr(builder_.CreateICmpNE(status, n(0)), exit_, next);
    builder_.SetInsertPoint(next);
  }
  llvm::Value *coerce(llvm::Value *value, llvm::Type *type) {
    if (value->getType() == type)
      return value;
    if (auto *c = llvm::dyn_cast<llvm::ConstantInt>(value)) {
      if (type->isDoubleTy())
        return f(static_cast<double>(c->getSExtValue()));
      return llvm::ConstantInt::get(type, c->getSExtValue());
    }
    if (auto *c = llvm::dyn_cast<llvm::ConstantFP>(value); c && type->isIntegerTy())
      return llvm::ConstantInt::get(type, static_cast<std::int64_t>(c->getValueAPF().convertToDouble()));
    assert(false && "support call argument of the wrong type");
    return value;
  }
  /// A file the checker found (LOAD, RES; relative to vboxc's directory) as an absolute path,
  /// so the program reads the same file from whatever directory it runs in.
  llvm::Value *inputPath(const std::string &path) {
    llvm::SmallString<256> absolute(path);
    llvm::sys::fs::make_absolute(absolute);
    return builder_.CreateGlobalStringPtr(absolute.str(), "path");
  }
  llvm::Value *supportValue(const char *name) {
    return builder_.CreateCall(module_->getFunction(name), {program_});
  }

  /// A Scene IR value: a literal, or run-time arithmetic over {top} and the BOX bounds.
  llvm::Value *value(const ir::Value &v) {
    if (auto literal = v.literal())
      return f(*literal);
    std::vector<llvm::Value *> stack;
    for (const ir::ValueStep &step : v.steps()) {
      switch (step.kind) {
      case ir::ValueStep::Number: stack.push_back(f(step.number)); break;
      case ir::ValueStep::Top: stack.push_back(supportValue("vboxc_top")); break;
      case ir::ValueStep::Left: stack.push_back(supportValue("vboxc_box_left")); break;
      case ir::ValueStep::Right: stack.push_back(supportValue("vboxc_box_right")); break;
      case ir::ValueStep::Bottom: stack.push_back(supportValue("vboxc_box_bottom")); break;
      case ir::ValueStep::Negate: stack.back() = builder_.CreateFNeg(stack.back()); break;
      default: {
        llvm::Value *rhs = stack.back();
        stack.pop_back();
        llvm::Value *lhs = stack.back();
        switch (step.kind) {
        case ir::ValueStep::Add: stack.back() = builder_.CreateFAdd(lhs, rhs); break;
        case ir::ValueStep::Sub: stack.back() = builder_.CreateFSub(lhs, rhs); break;
        case ir::ValueStep::Mul: stack.back() = builder_.CreateFMul(lhs, rhs); break;
        default: stack.back() = builder_.CreateFDiv(lhs, rhs); break;
        }
      }
      }
    }
    return stack.back();
  }

  /// The selector as a vboxc_term array: (pointer, count). Bounds known only at run time are
  /// stored into a writable copy just before the op.
  std::pair<llvm::Value *, llvm::Value *> terms(const ir::Selector &selector) {
    if (selector.all())
      return {llvm::ConstantPointerNull::get(ptr()), n(0)};
    std::vector<llvm::Constant *> items;
    struct Late {
      std::size_t term;
      unsigned field;
      const ir::Value *value;
    };
    std::vector<Late> late;
    for (std::size_t i = 0; i < selector.terms.size(); ++i) {
      const ir::SelectorTerm &t = selector.terms[i];
      auto bound = [&](const std::optional<ir::Range> &r, bool high, unsigned field) -> llvm::Constant * {
        if (!r)
          return f(0);
        const ir::Value &v = high ? r->hi : r->lo;
        if (auto literal = v.literal())
          return f(*literal);
        late.push_back({i, field, &v});
        return f(0);
      };
      auto quad = [&](const std::array<double, 4> &q) {
        return llvm::ConstantArray::get(llvm::ArrayType::get(f64(), 4), {f(q[0]), f(q[1]), f(q[2]), f(q[3])});
      };
      items.push_back(llvm::ConstantStruct::get(
          termType(), {n(static_cast<int>(t.kind)), n(t.join == ir::SelectorTerm::Join::Or ? 1 : 0),
                       n(t.x ? 1 : 0), n(t.y ? 1 : 0), bound(t.x, false, 4), bound(t.x, true, 5),
                       bound(t.y, false, 6), bound(t.y, true, 7), quad(t.qx), quad(t.qy), f(t.ex),
                       f(t.ey), f(t.ea), f(t.eb), n(t.group), n(0)}));
    }
    auto *arrayType = llvm::ArrayType::get(termType(), items.size());
    llvm::GlobalVariable *array =
        global(llvm::ConstantArray::get(arrayType, items), "range", late.empty());
    for (const Late &l : late) {
      llvm::Value *term = builder_.CreateConstInBoundsGEP2_32(arrayType, array, 0, l.term);
      builder_.CreateStore(value(*l.value), builder_.CreateStructGEP(termType(), term, l.field));
    }
    return {array, n(static_cast<std::int64_t>(items.size()))};
  }

  // ---- kernels

  /// The vboxc_kernel_plan global of a phase, with its specialised entries (shared by equal
  /// plans); null pointer with --no-specialize.
  llvm::Value *kernels(const ir::Phase &phase) {
    if (!options_.specialise)
      return llvm::ConstantPointerNull::get(ptr());
    const KernelPlan plan = planFor(phase);
    // After RES of a checkpoint vboxc could not read, no material or gravity is known and
    // every feature may be live: a specialised copy would fold only the feature tests, which
    // the native reference build predicts for free, and clang's code for the rest measured
    // 0.90-0.97x of g++'s (docs/compiler.md), so such a phase runs the reference kernels.
    if (plan.offFeatures == 0 && plan.uniformFields == 0 && !plan.gravityBound)
      return llvm::ConstantPointerNull::get(ptr());
    auto found = plans_.find(plan);
    if (found != plans_.end())
      return found->second;
    llvm::Function *forces = entry(plan, Kernel::Forces);
    llvm::Function *integrate = entry(plan, Kernel::Integrate);
    // Bonds may exist in this phase, but whether one does is known only when it starts
    // (detachment's BOND bonds nothing at its TOLERATE): a force kernel without the bond
    // features serves a world with no intact bond. The integrate kernel reads no bond.
    llvm::Constant *unbonded = llvm::ConstantPointerNull::get(ptr());
    if ((plan.offFeatures & kBondFeatures) != kBondFeatures) {
      KernelPlan withoutBonds = plan;
      withoutBonds.offFeatures |= kBondFeatures;
      unbonded = entry(withoutBonds, Kernel::Forces);
    }
    if (ir::hasErrors(issues_))
      return llvm::ConstantPointerNull::get(ptr());
    const vbox_material &m = plan.material;
    llvm::Constant *init = llvm::ConstantStruct::get(
        planType(), {n(plan.offFeatures), n(plan.uniformFields), f(m.fric), f(m.damp), f(m.kn),
                     f(m.ks), f(m.shear), f(m.poiss), n(m.model), n(plan.gravityBound ? 1 : 0),
                     f(plan.gx), f(plan.gy), forces, integrate, unbonded});
    llvm::GlobalVariable *g = global(init, ("plan." + std::to_string(plans_.size())).c_str());
    plans_.emplace(plan, g);
    return g;
  }

  enum class Kernel { Forces, Integrate };

  /// `plan` reduced to the config fields `kernel` reads (runtime/kernels/*.cpp), so plans
  /// that differ only in fields it ignores share its entry. The force kernel reads no DAMP,
  /// gravity or FIX: their feature bits are left set, gravity unbound, and DAMP bound as a
  /// uniform 0 (so a material uniform but for DAMP folds as a uniform one). The integrate
  /// kernel reads of the material only DAMP, and of the features only DAMPING, GRAVITY,
  /// FIXITIES and the ledger: the others are left set. Leaving a bit set changes no result
  /// bit (design.md §2), and a field bound here is one the kernel never loads.
  static KernelPlan readBy(KernelPlan plan, Kernel kernel) {
    constexpr std::uint32_t kIntegrateFeatures = VBOX_FEAT_DAMPING | VBOX_FEAT_GRAVITY | VBOX_FEAT_FIXITIES;
    if (kernel == Kernel::Forces) {
      plan.offFeatures &= ~kIntegrateFeatures;
      plan.uniformFields |= VBOX_UNIFORM_DAMP;
      plan.material.damp = 0;
      plan.gravityBound = false;
      plan.gx = plan.gy = 0;
      return plan;
    }
    KernelPlan read;
    read.offFeatures = plan.offFeatures & kIntegrateFeatures;
    read.uniformFields = plan.uniformFields & VBOX_UNIFORM_DAMP;
    read.material.damp = plan.material.damp;
    read.gravityBound = plan.gravityBound;
    read.gx = plan.gx;
    read.gy = plan.gy;
    return read;
  }

  /// The entry of one chunk kernel bound to what `phasePlan` fixes of the config fields that
  /// kernel reads (shared by plans equal in those): `vboxc_forces_N` or `vboxc_integrate_N`,
  /// numbered per kernel in order of creation.
  llvm::Function *entry(const KernelPlan &phasePlan, Kernel kernel) {
    const KernelPlan plan = readBy(phasePlan, kernel);
    auto found = entries_.find({plan, kernel});
    if (found != entries_.end())
      return found->second;
    std::vector<ConstantField> fields;
    vbox_kernel_config config{};
    if (plan.gravityBound) {
      config.gx = plan.gx;
      config.gy = plan.gy;
      fields.push_back(fieldOf(config, config.gx));
      fields.push_back(fieldOf(config, config.gy));
    }
    // A fully uniform material is the engine's own UNIFORM_MATERIAL case; a partly uniform
    // one names its shared fields in uniformFields (0 when none), which the engine never sets.
    std::uint64_t setBits = 0;
    const std::uint32_t u = plan.uniformFields;
    config.uniformFields = u == kAllMaterialFields ? 0u : u;
    fields.push_back(fieldOf(config, config.uniformFields));
    if (u == kAllMaterialFields)
      setBits = VBOX_FEAT_UNIFORM_MATERIAL;
    config.fric = plan.material.fric;
    config.damp = plan.material.damp;
    config.kn = plan.material.kn;
    config.ks = plan.material.ks;
    config.shear = plan.material.shear;
    config.poiss = plan.material.poiss;
    config.model = plan.material.model;
    const std::pair<std::uint32_t, ConstantField> materialFields[] = {
        {VBOX_UNIFORM_FRIC, fieldOf(config, config.fric)},
        {VBOX_UNIFORM_DAMP, fieldOf(config, config.damp)},
        {VBOX_UNIFORM_KN, fieldOf(config, config.kn)},
        {VBOX_UNIFORM_KS, fieldOf(config, config.ks)},
        {VBOX_UNIFORM_SHEAR, fieldOf(config, config.shear)},
        {VBOX_UNIFORM_POISS, fieldOf(config, config.poiss)},
        {VBOX_UNIFORM_MODEL, fieldOf(config, config.model)}};
    for (const auto &[bit, field] : materialFields)
      if (u & bit)
        fields.push_back(field);
    // The feature word is a literal too: every bit the phase may use is set, whether or not
    // the world turns out to use it (after RES: every bit), so the kernels test no feature at
    // run time. A set bit without its data changes no result bit (design.md §2: a bond,
    // wall, FIX, second-model, DAMP or zero-gravity test on a world without them); useKernels
    // refuses a world using a cleared bit.
    constexpr std::uint32_t kAllFeatures = (VBOX_FEAT_LEDGER << 1) - 1;
    const std::vector<MaskedField> masked{
        {offsetof(vbox_kernel_config, features), 4, kAllFeatures,
         (kAllFeatures & ~plan.offFeatures & ~VBOX_FEAT_UNIFORM_MATERIAL) | setBits}};
    const bool forces = kernel == Kernel::Forces;
    unsigned &count = forces ? forcesCount_ : integrateCount_;
    auto defined = defineFieldBoundEntry(
        *module_, forces ? "vbox_kernel_contact_forces" : "vbox_kernel_integrate",
        sizeof(vbox_kernel_config), alignof(vbox_kernel_config), fields, masked,
        (forces ? kForcesKernelPrefix : kIntegrateKernelPrefix) + std::to_string(count++));
    if (!defined) {
      error({}, llvm::toString(defined.takeError()));
      return nullptr;
    }
    entries_.emplace(std::pair(plan, kernel), *defined);
    return *defined;
  }

  // ---- main

  void defineMain() {
    auto *type = llvm::FunctionType::get(i32(), {i32(), ptr()}, false);
    main_ = llvm::Function::Create(type, llvm::GlobalValue::ExternalLinkage, "main", *module_);
    llvm::BasicBlock *entry = llvm::BasicBlock::Create(context_, "entry", main_);
    exit_ = llvm::BasicBlock::Create(context_, "exit", main_);
    llvm::BasicBlock *started = llvm::BasicBlock::Create(context_, "started", main_);
    llvm::BasicBlock *refused = llvm::BasicBlock::Create(context_, "refused", main_);

    builder_.SetInsertPoint(entry);
    llvm::Value *exitCode = builder_.CreateAlloca(i32(), nullptr, "exitCode");
    builder_.CreateStore(n(0), exitCode);
    std::vector<llvm::Constant *> names;
    for (const std::string &g : scene_.groups)
      names.push_back(builder_.CreateGlobalStringPtr(g, "group"));
    llvm::Constant *groups = names.empty()
                                 ? static_cast<llvm::Constant *>(llvm::ConstantPointerNull::get(ptr()))
                                 : global(llvm::ConstantArray::get(llvm::ArrayType::get(ptr(), names.size()), names), "groups");
    program_ = builder_.CreateCall(module_->getFunction("vboxc_begin"),
                                   {main_->getArg(0), main_->getArg(1),
                                    builder_.CreateGlobalStringPtr(scene_.name, "script"), groups,
                                    n(static_cast<std::int64_t>(names.size())), exitCode});
    builder_.CreateCondBr(builder_.CreateIsNull(program_), refused, started);
    builder_.SetInsertPoint(refused);
    builder_.CreateRet(builder_.CreateLoad(i32(), exitCode));

    builder_.SetInsertPoint(exit_);
    exitStatus_ = builder_.CreatePHI(i32(), 0, "status");
    builder_.CreateRet(builder_.CreateCall(module_->getFunction("vboxc_end"), {program_, exitStatus_}));

    builder_.SetInsertPoint(started);
    for (const ir::Op &o : scene_.ops) {
      line_ = o.loc.line;
      loc_ = o.loc;
      std::visit([&](const auto &payload) { lower(payload); }, o.payload);
      if (ir::isRun(o))
        ++phase_;
    }
    exitStatus_->addIncoming(n(0), builder_.GetInsertBlock());
    builder_.CreateBr(exit_);
  }

  void lower(const std::monostate &) {}
  void lower(const ir::StartSceneOp &) {}
  void lower(const ir::RestoreOp &o) {
    op("vboxc_restore", {inputPath(o.path), n(absentFeatures(scene_.features))});
  }
  void lower(const ir::LoadOp &o) {
    auto bound = [&](const std::optional<ir::Range> &r, bool high) {
      return r ? value(high ? r->hi : r->lo) : f(0);
    };
    op("vboxc_load", {inputPath(o.path), f(o.scale), n(o.x ? 1 : 0),
                      bound(o.x, false), bound(o.x, true), n(o.y ? 1 : 0), bound(o.y, false),
                      bound(o.y, true)});
  }
  void lower(const ir::SetBoxOp &o) {
    op("vboxc_box", {f(o.left), f(o.right), f(o.bottom), f(o.height)});
  }
  void lower(const ir::CreateWallOp &o) {
    velocity_[o.id] = {0, 0};
    op("vboxc_wall_create", {n(o.id), f(o.x1), f(o.y1), f(o.x2), f(o.y2), f(o.kn), f(o.ks), f(o.fric),
                             n(o.colour)});
  }
  void lower(const ir::ModifyWallOp &o) {
    auto &v = velocity_[o.id];
    v.first = o.xv.value_or(v.first);
    v.second = o.yv.value_or(v.second);
    const unsigned mask = (o.xv ? 1u : 0u) | (o.yv ? 2u : 0u) | (o.fric ? 4u : 0u) |
                          (o.kn ? 8u : 0u) | (o.ks ? 16u : 0u);
    if (o.colour)
      op("vboxc_wall_colour", {n(o.id), n(*o.colour)});
    if (mask)
      op("vboxc_wall_modify", {n(o.id), n(mask), f(v.first), f(v.second), f(o.fric.value_or(0)),
                               f(o.kn.value_or(0)), f(o.ks.value_or(0))});
  }
  void lower(const ir::CreateBallOp &o) {
    op("vboxc_ball", {n(o.id), f(o.x), f(o.y), f(o.radius), n(o.colour), n(o.group)});
  }
  void lower(const ir::GenerateOp &o) {
    std::vector<llvm::Constant *> radii;
    for (double r : o.radii)
      radii.push_back(f(r));
    llvm::GlobalVariable *list =
        global(llvm::ConstantArray::get(llvm::ArrayType::get(f64(), radii.size()), radii), "radii");
    op("vboxc_generate",
       {llvm::ConstantInt::get(builder_.getInt64Ty(), o.requested), list,
        n(static_cast<std::int64_t>(radii.size())), value(o.x.lo), value(o.x.hi), value(o.y.lo),
        value(o.y.hi), n(o.colour), n(o.group)});
  }
  void lower(const ir::GenerateLineOp &o) {
    const unsigned mask = (o.kn ? VBOX_MAT_KN : 0u) | (o.ks ? VBOX_MAT_KS : 0u) | (o.fric ? VBOX_MAT_FRIC : 0u);
    op("vboxc_gline", {f(o.x1), f(o.y1), f(o.x2), f(o.y2), f(o.radius), f(o.cratio), n(mask),
                       f(o.kn.value_or(0)), f(o.ks.value_or(0)), f(o.fric.value_or(0)),
                       n(o.colour), n(o.group)});
  }
  void lower(const ir::SetPropertiesOp &o) {
    unsigned mask = 0;
    auto field = [&](const std::optional<double> &v, unsigned bit) {
      if (v)
        mask |= bit;
      return f(v.value_or(0));
    };
    llvm::Constant *fields[] = {field(o.density, VBOX_MAT_DENSITY), field(o.fric, VBOX_MAT_FRIC),
                                field(o.damp, VBOX_MAT_DAMP),       field(o.kn, VBOX_MAT_KN),
                                field(o.ks, VBOX_MAT_KS),           field(o.shear, VBOX_MAT_SHEAR),
                                field(o.poiss, VBOX_MAT_POISS)};
    if (o.model)
      mask |= VBOX_MAT_MODEL;
    const unsigned model = o.model == ir::ContactModel::Hertz ? VBOX_MODEL_HERTZ : VBOX_MODEL_LINEAR;
    if (mask) {
      std::vector<llvm::Constant *> values(std::begin(fields), std::end(fields));
      values.push_back(n(model));
      llvm::GlobalVariable *material = global(llvm::ConstantStruct::get(materialType(), values), "material");
      auto [array, count] = terms(o.selector);
      op("vboxc_set_material", {array, count, n(mask), material});
    }
    if (o.colour) {
      auto [array, count] = terms(o.selector);
      op("vboxc_set_colour", {array, count, n(*o.colour)});
    }
    if (o.group) {
      auto [array, count] = terms(o.selector);
      op("vboxc_set_group", {array, count, n(*o.group)});
    }
  }
  void lower(const ir::CreateBondsOp &o) {
    auto [array, count] = terms(o.selector);
    if (o.kind == ir::CreateBondsOp::Kind::Parallel)
      op("vboxc_bond_elastic", {array, count, f(o.ebmod), f(o.gbmod), f(o.tstrength),
                                f(o.sstrength), f(o.tolerate), f(o.rext)});
    else
      op("vboxc_bond_contact", {array, count, f(o.nbond), f(o.sbond), f(o.tolerate), f(o.rext)});
  }
  void lower(const ir::BreakBondsOp &o) {
    auto [array, count] = terms(o.selector);
    op("vboxc_bond_break", {array, count});
  }
  void lower(const ir::FixOp &o) {
    auto [array, count] = terms(o.selector);
    op("vboxc_fix", {array, count, n(fixFlags(o.axes))});
  }
  void lower(const ir::FreeOp &o) {
    auto [array, count] = terms(o.selector);
    op("vboxc_free", {array, count, n(fixFlags(o.axes))});
  }
  static unsigned fixFlags(unsigned axes) {
    return ((axes & ir::kAxisX) ? VBOX_FIX_X : 0u) | ((axes & ir::kAxisY) ? VBOX_FIX_Y : 0u) |
           ((axes & ir::kAxisSpin) ? VBOX_FIX_SPIN : 0u);
  }
  void lower(const ir::SetVelocityOp &o) {
    const unsigned mask = (o.xv ? VBOX_VEL_X : 0u) | (o.yv ? VBOX_VEL_Y : 0u) | (o.spin ? VBOX_VEL_SPIN : 0u);
    auto [array, count] = terms(o.selector);
    op("vboxc_velocity", {array, count, n(mask), f(o.xv.value_or(0)), f(o.yv.value_or(0)),
                          f(o.spin.value_or(0))});
  }
  void lower(const ir::DeleteOp &o) {
    auto [array, count] = terms(o.selector);
    op("vboxc_delete", {array, count});
  }
  void lower(const ir::ExportOp &o) {
    auto [array, count] = terms(o.selector);
    op("vboxc_export", {array, count, builder_.CreateGlobalStringPtr(o.path, "path"),
                        n(o.withGroup ? 1 : 0)});
  }
  void lower(const ir::SetParamOp &o) {
    using Key = ir::SetParamOp::Key;
    switch (o.key) {
    case Key::Dt: op("vboxc_set_param", {n(VBOX_PARAM_DT), f(o.value)}); break;
    case Key::Disk: op("vboxc_set_param", {n(VBOX_PARAM_DISK), f(o.value)}); break;
    case Key::Gravity: op("vboxc_set_gravity", {f(o.value), f(o.value2)}); break;
    case Key::Seed: op("vboxc_seed", {f(o.value)}); break;
    case Key::Frac: op("vboxc_set_param", {n(VBOX_PARAM_FRAC), f(o.value)}); break;
    case Key::StepBar:
      op("vboxc_stepbar", {llvm::ConstantInt::get(builder_.getInt64Ty(), steps(o.value))});
      break;
    case Key::SaveInterval: everySteps(VBOXC_OUTPUT_SAV, o.value); break;
    case Key::PrintInterval: everySteps(VBOXC_OUTPUT_PRINT, o.value); break;
    case Key::PsInterval: everySteps(VBOXC_OUTPUT_PS, o.value); break;
    case Key::VtkInterval: everySteps(VBOXC_OUTPUT_VTK, o.value); break;
    }
  }
  static std::int64_t steps(double value) { return value > 0 ? static_cast<std::int64_t>(value) : 0; }
  /// The writer of an output kind; main refers only to the writers the scene uses, so the
  /// others and what they pull in (VTK, cairo) are dropped by section garbage collection.
  llvm::Value *writer(int kind) {
    static const char *names[VBOXC_OUTPUT_KINDS] = {"vboxc_write_print", "vboxc_write_vtk",
                                                    "vboxc_write_ps", "vboxc_write_sav"};
    llvm::Function *w = module_->getFunction(names[kind]);
    assert(w && "output writer missing from the support bitcode");
    return w;
  }
  void everySteps(int kind, double value) {
    const std::int64_t every = steps(value);
    op("vboxc_every_steps", {n(kind), llvm::ConstantInt::get(builder_.getInt64Ty(), every),
                             every > 0 ? writer(kind) : llvm::ConstantPointerNull::get(ptr())});
  }
  void lower(const ir::RunOp &o) {
    op("vboxc_run", {kernels(scene_.phases.at(phase_)),
                     llvm::ConstantInt::get(builder_.getInt64Ty(), o.steps)});
  }
  void lower(const ir::RunUntilWallMovedOp &o) {
    const std::pair<int, const std::optional<double> *> intervals[] = {
        {VBOXC_OUTPUT_SAV, &o.save}, {VBOXC_OUTPUT_PRINT, &o.print}, {VBOXC_OUTPUT_PS, &o.ps},
        {VBOXC_OUTPUT_VTK, &o.vtk}};
    for (const auto &[kind, interval] : intervals)
      if (*interval && **interval > 0)
        op("vboxc_every_distance", {n(kind), f(**interval), writer(kind)});
    op("vboxc_run_wall", {kernels(scene_.phases.at(phase_)), n(o.wall),
                          f(std::hypot(o.xmove, o.ymove))});
  }
  void lower(const ir::SaveOp &o) { op("vboxc_save", {builder_.CreateGlobalStringPtr(o.path, "path")}); }
  static int historyQuantity(ir::HistQuantity q) {
    switch (q) {
    case ir::HistQuantity::Step: return VBOXC_HIST_STEP;
    case ir::HistQuantity::Time: return VBOXC_HIST_TIME;
    case ir::HistQuantity::Kinetic: return VBOXC_HIST_KINETIC;
    case ir::HistQuantity::Bonds: return VBOXC_HIST_BONDS;
    case ir::HistQuantity::Residual: return VBOXC_HIST_RESIDUAL;
    case ir::HistQuantity::WallXForce: return VBOXC_HIST_WALL_XFORCE;
    case ir::HistQuantity::WallYForce: return VBOXC_HIST_WALL_YFORCE;
    case ir::HistQuantity::WallXDisp: return VBOXC_HIST_WALL_XDISP;
    case ir::HistQuantity::WallYDisp: return VBOXC_HIST_WALL_YDISP;
    }
    return VBOXC_HIST_QUANTITIES;
  }
  void lower(const ir::HistoryOp &o) {
    op("vboxc_history", {n(o.id), llvm::ConstantInt::get(builder_.getInt64Ty(), o.interval),
                         n(historyQuantity(o.quantity)), n(ir::isWallQuantity(o.quantity) ? o.wall : 0)});
  }
  void lower(const ir::PlotOp &o) { op("vboxc_plot", {n(o.yId), n(o.xId)}); }
  void lower(const ir::StopOp &) {}

  const ir::Scene &scene_;
  llvm::LLVMContext &context_;
  const LowerOptions &options_;
  std::vector<Issue> &issues_;
  llvm::IRBuilder<> builder_;
  std::unique_ptr<llvm::Module> module_;
  llvm::Function *main_ = nullptr;
  llvm::BasicBlock *exit_ = nullptr;
  llvm::PHINode *exitStatus_ = nullptr;
  llvm::Value *program_ = nullptr;
  llvm::StructType *termType_ = nullptr;
  std::uint32_t line_ = 0;
  ir::Location loc_;
  std::size_t phase_ = 0;
  std::map<KernelPlan, llvm::GlobalVariable *> plans_;
  std::map<std::pair<KernelPlan, Kernel>, llvm::Function *> entries_;
  unsigned forcesCount_ = 0, integrateCount_ = 0;
  std::map<int, std::pair<double, double>> velocity_;
};

} // namespace

std::unique_ptr<llvm::Module> lowerScene(const ir::Scene &scene, llvm::LLVMContext &context,
                                         const LowerOptions &options,
                                         std::vector<ir::Issue> &issues) {
  return Lowering(scene, context, options, issues).run();
}

} // namespace vbox::codegen
