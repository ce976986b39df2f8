// Which global-memory header slots a program reads (docs/isa.md "Executables",
// .trax.slots), so that the simulator builds only the scene parts the program
// can reach.
#pragma once

#include <llvm/IR/Module.h>

#include <cstdint>

namespace trax::driver {

// After whole-program optimisation. A load from a constant global-memory word k
// < 64 sets bit k. A load whose address is derived from a value read from
// global memory (a part's address) reads no header slot. Any other address
// (computed from thread ids, loop counters, arguments) might be any slot: then
// every bit is set.
uint64_t computeSlotMask(const llvm::Module &module);

// Adds the mask as a 64-bit little-endian word in section .trax.slots.
void recordSlotMask(llvm::Module &module, uint64_t mask);

} // namespace trax::driver
