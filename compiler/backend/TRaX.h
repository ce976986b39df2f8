//===-- TRaX.h - Top-level interface for the TRaX backend -------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAX_H
#define LLVM_LIB_TARGET_TRAX_TRAX_H

#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "llvm/Support/CodeGen.h"

namespace llvm {
class AsmPrinter;
class FunctionPass;
class MachineInstr;
class MCInst;
class TRaXTargetMachine;

FunctionPass *createTRaXISelDag(TRaXTargetMachine &TM, CodeGenOptLevel OptLevel);
/// Spills values live through register-starved loops around them (before RA).
FunctionPass *createTRaXSplitAroundLoopsPass();
/// Located errors for inline asm that TRaX cannot honour, before selection.
FunctionPass *createTRaXInlineAsmCheckPass(const TRaXTargetMachine &TM);

/// Address spaces (docs/isa.md "Memory").
namespace TRaXAS {
enum : unsigned { Local = 0, GlobalMemory = 1, GlobalRegisters = 2 };
} // namespace TRaXAS
} // namespace llvm

#endif
