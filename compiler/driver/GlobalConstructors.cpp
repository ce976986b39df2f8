// Reads and removes a module's constructor list (GlobalConstructors.h).
#include "GlobalConstructors.h"

#include <llvm/IR/Constants.h>

#include <algorithm>

namespace trax::driver {

std::vector<llvm::Function *> takeGlobalConstructors(llvm::Module &module) {
  llvm::GlobalVariable *ctors = module.getGlobalVariable("llvm.global_ctors");
  if (!ctors || !ctors->hasInitializer())
    return {};
  std::vector<std::pair<uint64_t, llvm::Function *>> calls;
  if (auto *list = llvm::dyn_cast<llvm::ConstantArray>(ctors->getInitializer()))
    for (llvm::Value *entry : list->operands()) {
      auto *fields = llvm::cast<llvm::ConstantStruct>(entry);
      auto *priority = llvm::cast<llvm::ConstantInt>(fields->getOperand(0));
      if (auto *f = llvm::dyn_cast<llvm::Function>(
              fields->getOperand(1)->stripPointerCasts()))
        calls.emplace_back(priority->getZExtValue(), f);
    }
  std::stable_sort(
      calls.begin(), calls.end(),
      [](const auto &a, const auto &b) { return a.first < b.first; });
  ctors->eraseFromParent();
  std::vector<llvm::Function *> functions;
  for (auto &[priority, f] : calls)
    functions.push_back(f);
  return functions;
}

} // namespace trax::driver
