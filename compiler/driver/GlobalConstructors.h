// A module's global constructors (llvm.global_ctors) in the order C++ runs
// them. Both builds move them: a whole TRaX program calls them from _start, a
// --host program at the start of each TRaX thread; each thread has its own
// globals either way.
#pragma once

#include <llvm/IR/Function.h>
#include <llvm/IR/Module.h>

#include <vector>

namespace trax::driver {

// Removes llvm.global_ctors and returns its functions by priority (stable for
// equal priorities); empty when the module has none.
std::vector<llvm::Function *> takeGlobalConstructors(llvm::Module &module);

} // namespace trax::driver
