// LLVM's standard optimisation pipelines, run with the TRaX TargetMachine when
// the backend is available (its cost model and TargetTransformInfo), otherwise
// target-independently.
#pragma once

#include <llvm/IR/Module.h>
#include <llvm/Target/TargetMachine.h>

namespace trax::driver {

enum class Pipeline {
  PerModule, // -S / -emit-llvm on one file, and the whole program after linking
  PreLink    // -c: objects are bitcode, optimised again as a whole at link time
};

void optimizeModule(llvm::Module &module, llvm::TargetMachine *machine,
                    int optLevel, Pipeline pipeline);

} // namespace trax::driver
