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

/// The encoding (0..63) of a register written r0..r63 or by a software name of
/// docs/isa.md (zero ra sp fp a0-a7 t0-t23 s0-s27), lower case; -1 if it is none.
/// The assembler and inline-asm register constraints share it.
inline int registerEncoding(StringRef Name) {
  if (Name == "zero")
    return 0;
  if (Name == "ra")
    return 1;
  if (Name == "sp")
    return 2;
  if (Name == "fp")
    return 3;
  unsigned Index;
  if (Name.size() < 2 || Name.drop_front().getAsInteger(10, Index) ||
      (Name.size() > 2 && Name[1] == '0'))
    return -1;
  struct Bank {
    char Letter;
    unsigned First, Count;
  };
  for (Bank B : {Bank{'r', 0, 64}, Bank{'a', 4, 8}, Bank{'t', 12, 24},
                 Bank{'s', 36, 28}})
    if (Name[0] == B.Letter && Index < B.Count)
      return B.First + Index;
  return -1;
}
} // namespace llvm::TRaXII

#endif
