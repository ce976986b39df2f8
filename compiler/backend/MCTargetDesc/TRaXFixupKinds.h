//===-- TRaXFixupKinds.h - TRaX fixups --------------------------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXFIXUPKINDS_H
#define LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXFIXUPKINDS_H

#include "llvm/MC/MCFixup.h"

namespace llvm::TRaX {
// One per relocation of docs/isa.md; FK_Data_4 is R_TRAX_32.
enum Fixups {
  fixup_trax_hi20 = FirstTargetFixupKind, // lui imm[19:0] = (S + A) >> 12
  fixup_trax_lo12,                        // I/S imm[13:0] = (S + A) & 0xfff
  fixup_trax_branch,                      // B imm[13:0] = (S + A - P) / 4
  fixup_trax_jump,                        // J imm[19:0] = (S + A - P) / 4
  LastTargetFixupKind,
  NumTargetFixupKinds = LastTargetFixupKind - FirstTargetFixupKind
};
} // namespace llvm::TRaX

#endif
