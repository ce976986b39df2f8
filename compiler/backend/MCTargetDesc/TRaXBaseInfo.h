//===-- TRaXBaseInfo.h - Definitions shared by codegen and MC ---*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXBASEINFO_H
#define LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXBASEINFO_H

#include "llvm/ADT/StringRef.h"
#include "llvm/Support/MathExtras.h"
#include <cstdint>

namespace llvm::TRaXII {
/// Machine operand flags: which half of a symbol's address an operand takes.
enum TOF : unsigned { MO_None = 0, MO_HI = 1, MO_LO = 2 };

/// The `lui` part of a 32-bit constant; `addi` adds the low 12 bits, which are never
/// negative, so (unlike RISC-V) no carry correction is needed.
inline uint32_t hi20(int64_t Value) { return (uint64_t(Value) >> 12) & 0xfffff; }
inline uint32_t lo12(int64_t Value) { return uint64_t(Value) & 0xfff; }
} // namespace llvm::TRaXII

#endif
