// Turns the front end's riscv32 IR into TRaX IR: the triple, the (identical)
// datalayout, no RISC-V CPU/feature attributes or module flags, and the exact
// memory effects of the reserved __trax_* operations (docs/backend.md) so the
// optimiser can move them correctly.
#pragma once

#include <llvm/IR/Module.h>

namespace trax::driver {

inline constexpr const char *traxTriple = "trax-unknown-elf";
inline constexpr const char *traxDataLayout = "e-m:e-p:32:32-i64:64-n32-S128";

// `fmaInstruction`: the program is built with -mfma (MathCalls.h).
void retargetToTrax(llvm::Module &module, bool fmaInstruction);

} // namespace trax::driver
