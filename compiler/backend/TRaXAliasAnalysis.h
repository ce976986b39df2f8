//===-- TRaXAliasAnalysis.h - TRaX address-space alias analysis -*- C++ -*-===//
//
// The local store (0), global memory (1) and the global registers (2) are disjoint
// memories: no pointer into one aliases a pointer into another. Generic alias analysis
// cannot know that (address spaces are target-defined); this tells the optimiser and
// the machine scheduler, so that e.g. a scene load is not reloaded after a store to a
// stack array.
//
//===----------------------------------------------------------------------===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAXALIASANALYSIS_H
#define LLVM_LIB_TARGET_TRAX_TRAXALIASANALYSIS_H

#include "llvm/Analysis/AliasAnalysis.h"

namespace llvm {
class ImmutablePass;

class TRaXAAResult : public AAResultBase {
public:
  AliasResult alias(const MemoryLocation &LocA, const MemoryLocation &LocB,
                    AAQueryInfo &AAQI, const Instruction *CtxI);
  bool invalidate(Function &, const PreservedAnalyses &,
                  FunctionAnalysisManager::Invalidator &) {
    return false; // stateless
  }
};

/// New pass manager analysis (registered by TRaXTargetMachine for PassBuilder).
class TRaXAA : public AnalysisInfoMixin<TRaXAA> {
  friend AnalysisInfoMixin<TRaXAA>;
  static AnalysisKey Key;

public:
  using Result = TRaXAAResult;
  TRaXAAResult run(Function &F, FunctionAnalysisManager &AM) {
    return TRaXAAResult();
  }
};

/// Legacy pass manager hook (the code generator's IR passes).
ImmutablePass *createTRaXExternalAAWrapperPass();

} // namespace llvm

#endif
