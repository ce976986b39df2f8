#include "Retarget.h"

#include "MathCalls.h"

#include <llvm/ADT/StringSwitch.h>
#include <llvm/IR/Attributes.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/InstrTypes.h>
#include <llvm/IR/Metadata.h>
#include <llvm/Support/ModRef.h>

namespace trax::driver {

namespace {

using llvm::MemoryEffects;
using llvm::ModRefInfo;

enum class Effect { Pure, Private, PrintArgs, Synchronising, NoReturn };

// How each operation touches memory. Pure ones may be hoisted and CSE'd;
// "private" ones (rand, clock, printing) only touch state no IR can see;
// synchronising ones may read and write any memory, so no global-memory access
// moves across them.
std::optional<Effect> effectOf(llvm::StringRef name) {
  return llvm::StringSwitch<std::optional<Effect>>(name)
      .Cases("__trax_threadid", "__trax_coreid", "__trax_l2id", Effect::Pure)
      .Cases("__trax_rsqrt", "__trax_rcp", Effect::Pure)
      .Cases("__trax_rand", "__trax_clock", "__trax_printi", "__trax_printf",
             Effect::Private)
      .Case("__trax_print", Effect::PrintArgs)
      .Cases("__trax_barrier", "__trax_semacq", "__trax_semrel",
             "__trax_gincreset", Effect::Synchronising)
      .Case("__trax_halt", Effect::NoReturn)
      .Default(std::nullopt);
}

// Attributes a declaration in the source may carry (`__attribute__((const))` on
// __trax_gincreset, say) that would let the optimiser merge, drop or move the
// operation; clang copies them to the call sites too.
constexpr llvm::Attribute::AttrKind declaredEffects[] = {
    llvm::Attribute::Memory, llvm::Attribute::WillReturn,
    llvm::Attribute::NoSync, llvm::Attribute::NoReturn,
    llvm::Attribute::Speculatable};

void annotateOperation(llvm::Function &f, Effect effect) {
  // The effects are the operation's, whatever the declaration said.
  for (llvm::Attribute::AttrKind kind : declaredEffects) {
    f.removeFnAttr(kind);
    for (llvm::User *user : f.users())
      if (auto *call = llvm::dyn_cast<llvm::CallBase>(user))
        if (call->getCalledOperand() == &f)
          call->removeFnAttr(kind);
  }
  f.addFnAttr(llvm::Attribute::NoUnwind);
  switch (effect) {
  case Effect::Pure:
    f.setMemoryEffects(MemoryEffects::none());
    f.addFnAttr(llvm::Attribute::WillReturn);
    f.addFnAttr(llvm::Attribute::NoSync);
    break;
  case Effect::Private:
    f.setMemoryEffects(MemoryEffects::inaccessibleMemOnly());
    f.addFnAttr(llvm::Attribute::WillReturn);
    f.addFnAttr(llvm::Attribute::NoSync);
    break;
  case Effect::PrintArgs:
    // Reads any memory: a %s string is reached through a word of the argument
    // array, not through a pointer argument, so argmem would let the
    // optimiser drop the stores that fill a local buffer before it is printed.
    f.setMemoryEffects(MemoryEffects::inaccessibleMemOnly() |
                       MemoryEffects::readOnly());
    f.addFnAttr(llvm::Attribute::WillReturn);
    f.addFnAttr(llvm::Attribute::NoSync);
    break;
  case Effect::Synchronising:
    break;
  case Effect::NoReturn:
    f.addFnAttr(llvm::Attribute::NoReturn);
    f.setMemoryEffects(MemoryEffects::inaccessibleMemOnly());
    break;
  }
}

} // namespace

void retargetToTrax(llvm::Module &module, bool fmaInstruction) {
  callRuntimeForFloatMath(module, fmaInstruction);
  module.setTargetTriple(traxTriple);
  module.setDataLayout(traxDataLayout);
  for (llvm::Function &f : module) {
    f.removeFnAttr("target-cpu");
    f.removeFnAttr("target-features");
    f.removeFnAttr("tune-cpu");
    if (f.isDeclaration())
      if (auto effect = effectOf(f.getName()))
        annotateOperation(f, *effect);
  }
  // Drop the RISC-V ABI module flags; keep the rest (debug info version, wchar
  // size, ...).
  if (llvm::NamedMDNode *flags = module.getModuleFlagsMetadata()) {
    llvm::SmallVector<llvm::MDNode *, 8> kept;
    for (llvm::MDNode *flag : flags->operands()) {
      auto *name = flag->getNumOperands() > 1
                       ? llvm::dyn_cast<llvm::MDString>(flag->getOperand(1))
                       : nullptr;
      llvm::StringRef n = name ? name->getString() : "";
      if (n == "target-abi" || n == "SmallDataLimit" || n.starts_with("riscv"))
        continue;
      kept.push_back(flag);
    }
    flags->clearOperands();
    for (llvm::MDNode *flag : kept)
      flags->addOperand(flag);
  }
}

} // namespace trax::driver
