// Whole-program preparation: the program's modules and the runtime bitcode
// linked into one, static constructors run from _start, everything but the
// entry internalised and marked for inlining (TRaX's stack lives in a small
// local store), unused runtime code dropped by the optimiser afterwards.
#pragma once

#include <llvm/IR/Module.h>

#include <memory>
#include <string>
#include <vector>

namespace trax::driver {

// Links `units` (at least one) and the runtime bitcode at `runtimePath`.
// Returns null after printing a "trax-cc: error: ..." message.
std::unique_ptr<llvm::Module>
linkProgram(std::vector<std::unique_ptr<llvm::Module>> units,
            const std::string &runtimePath,
            const std::vector<std::string> &inputNames, bool traxMainReported);

// Internalises everything except the entry and the functions the backend may
// call, and marks every other function always-inline (unless it is noinline).
void prepareForWholeProgramOptimisation(llvm::Module &module,
                                        bool inlineEverything);

} // namespace trax::driver
