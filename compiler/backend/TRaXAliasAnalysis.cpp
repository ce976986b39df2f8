//===-- TRaXAliasAnalysis.cpp - TRaX address-space alias analysis ---------===//

#include "TRaXAliasAnalysis.h"
#include "TRaX.h"
#include "llvm/IR/Instruction.h"
#include "llvm/IR/Type.h"

using namespace llvm;

AnalysisKey TRaXAA::Key;

static bool isKnownAddressSpace(unsigned AS) {
  return AS == TRaXAS::Local || AS == TRaXAS::GlobalMemory ||
         AS == TRaXAS::GlobalRegisters;
}

AliasResult TRaXAAResult::alias(const MemoryLocation &LocA,
                                const MemoryLocation &LocB, AAQueryInfo &AAQI,
                                const Instruction *CtxI) {
  unsigned ASA = LocA.Ptr->getType()->getPointerAddressSpace();
  unsigned ASB = LocB.Ptr->getType()->getPointerAddressSpace();
  if (ASA != ASB && isKnownAddressSpace(ASA) && isKnownAddressSpace(ASB))
    return AliasResult::NoAlias;
  return AAResultBase::alias(LocA, LocB, AAQI, CtxI);
}

ImmutablePass *llvm::createTRaXExternalAAWrapperPass() {
  return createExternalAAWrapperPass([](Pass &, Function &, AAResults &AAR) {
    static TRaXAAResult Result; // stateless, so one shared instance serves all
    AAR.addAAResult(Result);
  });
}
