// Per-thread globals and constructors for --host programs (HostGlobals.h).
#include "HostGlobals.h"

#include "GlobalConstructors.h"

#include <llvm/ADT/SmallPtrSet.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/Transforms/Utils/ModuleUtils.h>


namespace trax::driver {

namespace {

// Globals a thread can have its own copy of: defined here and not merged with
// other translation units' copies (comdat, linkonce and weak definitions must
// agree with the definition in objects we do not rewrite).
bool mayBeThreadLocal(const llvm::GlobalVariable &g) {
  if (g.isDeclaration() || g.isThreadLocal() ||
      g.getName().starts_with("llvm.") || g.hasComdat())
    return false;
  return g.hasExternalLinkage() || g.hasLocalLinkage();
}

// The globals a constant refers to.
void collectReferenced(const llvm::Constant *c,
                       llvm::SmallPtrSetImpl<llvm::GlobalVariable *> &out,
                       llvm::SmallPtrSetImpl<const llvm::Constant *> &seen) {
  if (!seen.insert(c).second)
    return;
  if (auto *g = llvm::dyn_cast<llvm::GlobalVariable>(c)) {
    out.insert(const_cast<llvm::GlobalVariable *>(g));
    return;
  }
  for (const llvm::Use &operand : c->operands())
    if (auto *child = llvm::dyn_cast<llvm::Constant>(operand.get()))
      collectReferenced(child, out, seen);
}

llvm::SmallPtrSet<llvm::GlobalVariable *, 4>
referencedBy(const llvm::GlobalVariable &g) {
  llvm::SmallPtrSet<llvm::GlobalVariable *, 4> out;
  llvm::SmallPtrSet<const llvm::Constant *, 32> seen;
  if (g.hasInitializer())
    collectReferenced(g.getInitializer(), out, seen);
  return out;
}

} // namespace

unsigned giveEachThreadItsGlobals(llvm::Module &module) {
  // Mutable globals become thread_local, and so does every global whose
  // initializer holds the address of one (the address of a thread_local
  // object is not a link-time constant: such a global gets its value when the
  // thread starts). A global the rewrite may not touch that holds such an
  // address keeps the referenced global shared.
  llvm::SmallPtrSet<llvm::GlobalVariable *, 16> local;
  for (llvm::GlobalVariable &g : module.globals())
    if (mayBeThreadLocal(g) && !g.isConstant())
      local.insert(&g);
  for (bool changed = true; changed;) {
    changed = false;
    for (llvm::GlobalVariable &g : module.globals()) {
      if (local.contains(&g) || g.getName().starts_with("llvm."))
        continue;
      for (llvm::GlobalVariable *r : referencedBy(g)) {
        if (!local.contains(r))
          continue;
        if (mayBeThreadLocal(g)) {
          local.insert(&g);
        } else {
          local.erase(r);
        }
        changed = true;
        break;
      }
    }
  }
  std::vector<std::pair<llvm::GlobalVariable *, llvm::Constant *>> stores;
  for (llvm::GlobalVariable *g : local) {
    for (llvm::GlobalVariable *r : referencedBy(*g))
      if (local.contains(r)) {
        stores.emplace_back(g, g->getInitializer());
        g->setInitializer(llvm::Constant::getNullValue(g->getValueType()));
        break;
      }
    g->setConstant(false);
    g->setThreadLocal(true);
  }
  std::vector<llvm::Function *> constructors = takeGlobalConstructors(module);
  if (stores.empty() && constructors.empty())
    return static_cast<unsigned>(local.size());

  // One function for the host runtime to call at the start of each TRaX
  // thread: the address-holding initial values, then the constructors.
  llvm::LLVMContext &context = module.getContext();
  auto *voidFn = llvm::FunctionType::get(llvm::Type::getVoidTy(context), false);
  auto *perThread =
      llvm::Function::Create(voidFn, llvm::GlobalValue::InternalLinkage,
                             "trax_host_thread_constructors", module);
  llvm::IRBuilder<> builder(llvm::BasicBlock::Create(context, "", perThread));
  for (auto &[g, value] : stores)
    builder.CreateStore(value, g);
  for (llvm::Function *f : constructors)
    builder.CreateCall(f);
  builder.CreateRetVoid();

  auto *registerType = llvm::FunctionType::get(
      llvm::Type::getVoidTy(context), {perThread->getType()}, false);
  llvm::FunctionCallee registerInit = module.getOrInsertFunction(
      "trax_host_register_thread_init", registerType);
  auto *atStart =
      llvm::Function::Create(voidFn, llvm::GlobalValue::InternalLinkage,
                             "trax_host_register_constructors", module);
  builder.SetInsertPoint(llvm::BasicBlock::Create(context, "", atStart));
  builder.CreateCall(registerInit, {perThread});
  builder.CreateRetVoid();
  llvm::appendToGlobalCtors(module, atStart, 65535);
  return static_cast<unsigned>(local.size()) + 1;
}

} // namespace trax::driver
