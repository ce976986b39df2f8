// Float math that clang emits as LLVM intrinsics (libc++'s std::sin(float) is
// __builtin_sinf, that is llvm.sin.f32) or as `frem` becomes calls to the C
// functions the runtime defines (sinf, fmodf, ...), before the runtime is
// linked. TRaX has no instruction for them, and LLVM would constant-fold an
// intrinsic with the compiler host's libm, so that a constant argument and a
// run-time one (or a --host build) could round differently. The same rewrite
// runs on --host IR, so both builds call the same implementation.
#pragma once

#include <llvm/IR/Module.h>

namespace trax::driver {

// Returns the number of operations rewritten. Without the fma instruction
// (TRaX code built without -mfma), `llvm.fma.f32` (std::fma, fmaf) becomes a
// call to the runtime's exact fmaf too: left to the backend, it would be a
// libcall that appears only after the runtime has been linked. The host always
// has an exact fma (its instruction or its C library's fmaf).
unsigned callRuntimeForFloatMath(llvm::Module &module,
                                 bool fmaInstruction = true);

} // namespace trax::driver
