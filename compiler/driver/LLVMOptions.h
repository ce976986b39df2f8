// -mllvm: LLVM's own command-line options (llvm::cl) for the optimiser and the
// TRaX backend, as clang's -mllvm passes them.
#pragma once

#include "Toolchain.h"

#include <string>
#include <vector>

namespace trax::driver {

// Loads the TRaX backend library first when it exists (its options register
// when it loads), then parses `args` once with llvm::cl. False after a
// "trax-cc: error: -mllvm: ..." message for an unknown or malformed option.
bool applyLLVMOptions(const std::vector<std::string> &args,
                      const Toolchain &toolchain);

} // namespace trax::driver
