// Rewrites float math intrinsics and `frem` into calls to the runtime's C
// math functions (MathCalls.h says why).
#include "MathCalls.h"

#include <llvm/ADT/StringSet.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>

namespace trax::driver {

namespace {

// The C function for a float intrinsic; empty for the ones TRaX does in one
// instruction (sqrt, fabs, minnum, maxnum, copysign; fma with -mfma) or LLVM
// expands inline.
llvm::StringRef runtimeFunctionFor(unsigned id) {
  switch (id) {
  case llvm::Intrinsic::sin: return "sinf";
  case llvm::Intrinsic::cos: return "cosf";
  case llvm::Intrinsic::tan: return "tanf";
  case llvm::Intrinsic::asin: return "asinf";
  case llvm::Intrinsic::acos: return "acosf";
  case llvm::Intrinsic::atan: return "atanf";
  case llvm::Intrinsic::sinh: return "sinhf";
  case llvm::Intrinsic::cosh: return "coshf";
  case llvm::Intrinsic::tanh: return "tanhf";
  case llvm::Intrinsic::exp: return "expf";
  case llvm::Intrinsic::exp2: return "exp2f";
  case llvm::Intrinsic::exp10: return "exp10f";
  case llvm::Intrinsic::log: return "logf";
  case llvm::Intrinsic::log2: return "log2f";
  case llvm::Intrinsic::log10: return "log10f";
  case llvm::Intrinsic::pow: return "powf";
  case llvm::Intrinsic::powi: return "__powisf2";
  case llvm::Intrinsic::floor: return "floorf";
  case llvm::Intrinsic::ceil: return "ceilf";
  case llvm::Intrinsic::trunc: return "truncf";
  case llvm::Intrinsic::round: return "roundf";
  case llvm::Intrinsic::roundeven: return "roundevenf";
  case llvm::Intrinsic::rint: return "rintf";
  case llvm::Intrinsic::nearbyint: return "nearbyintf";
  case llvm::Intrinsic::lround: return "lroundf";
  case llvm::Intrinsic::llround: return "llroundf";
  case llvm::Intrinsic::lrint: return "lrintf";
  case llvm::Intrinsic::llrint: return "llrintf";
  case llvm::Intrinsic::ldexp: return "ldexpf";
  default: return "";
  }
}

bool isRuntimeMathFunction(llvm::StringRef name) {
  static const llvm::StringSet<> names = [] {
    llvm::StringSet<> set;
    for (unsigned id = 1; id < llvm::Intrinsic::num_intrinsics; ++id)
      if (llvm::StringRef n = runtimeFunctionFor(id); !n.empty())
        set.insert(n);
    for (const char *n : {"fmodf", "sqrtf", "fabsf", "fminf", "fmaxf",
                          "copysignf", "hypotf", "cbrtf", "expm1f", "log1pf",
                          "remainderf", "fdimf", "frexpf", "modff", "scalbnf",
                          "asinhf", "acoshf", "atanhf", "atan2f", "fmaf",
                          "erff", "erfcf", "tgammaf", "lgammaf", "lgammaf_r",
                          "remquof", "scalblnf"})
      set.insert(n);
    return set;
  }();
  return names.contains(name);
}

bool isFloatOperation(const llvm::CallInst &call) {
  return call.arg_size() > 0 && call.getArgOperand(0)->getType()->isFloatTy();
}

llvm::CallInst *callInstead(llvm::Instruction &old, llvm::StringRef name,
                            llvm::ArrayRef<llvm::Value *> arguments) {
  llvm::Module &module = *old.getModule();
  llvm::SmallVector<llvm::Type *, 2> types;
  for (llvm::Value *a : arguments)
    types.push_back(a->getType());
  llvm::FunctionCallee callee = module.getOrInsertFunction(
      name, llvm::FunctionType::get(old.getType(), types, false));
  if (auto *f = llvm::dyn_cast<llvm::Function>(callee.getCallee())) {
    f->setDoesNotThrow();
    f->setDoesNotAccessMemory();
    f->setWillReturn();
  }
  llvm::IRBuilder<> builder(&old);
  llvm::CallInst *call = builder.CreateCall(callee, arguments);
  call->setDebugLoc(old.getDebugLoc());
  // Not a library call LLVM may fold with the compiler's own libm (--host
  // builds are not freestanding).
  call->addFnAttr(llvm::Attribute::NoBuiltin);
  call->copyFastMathFlags(&old);
  old.replaceAllUsesWith(call);
  return call;
}

} // namespace

unsigned callRuntimeForFloatMath(llvm::Module &module, bool fmaInstruction) {
  llvm::SmallVector<llvm::Instruction *, 32> done;
  for (llvm::Function &f : module) {
    for (llvm::Instruction &i : llvm::instructions(f)) {
      if (auto *direct = llvm::dyn_cast<llvm::CallInst>(&i);
          direct && !llvm::isa<llvm::IntrinsicInst>(direct)) {
        // A call the source wrote (sinf(x) in C): the same treatment.
        if (llvm::Function *callee = direct->getCalledFunction();
            callee && isRuntimeMathFunction(callee->getName()))
          direct->addFnAttr(llvm::Attribute::NoBuiltin);
      } else if (auto *call = llvm::dyn_cast<llvm::IntrinsicInst>(&i)) {
        llvm::StringRef name = runtimeFunctionFor(call->getIntrinsicID());
        if (call->getIntrinsicID() == llvm::Intrinsic::fma && !fmaInstruction)
          name = "fmaf";
        if (name.empty() || !isFloatOperation(*call) ||
            call->getType()->isVectorTy())
          continue;
        llvm::SmallVector<llvm::Value *, 2> arguments(call->args());
        callInstead(*call, name, arguments);
        done.push_back(call);
      } else if (i.getOpcode() == llvm::Instruction::FRem &&
                 i.getType()->isFloatTy()) {
        llvm::CallInst *call =
            callInstead(i, "fmodf", {i.getOperand(0), i.getOperand(1)});
        (void)call;
        done.push_back(&i);
      }
    }
  }
  for (llvm::Instruction *i : done)
    i->eraseFromParent();
  return static_cast<unsigned>(done.size());
}

} // namespace trax::driver
