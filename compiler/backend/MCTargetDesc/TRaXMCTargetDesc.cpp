//===-- TRaXMCTargetDesc.cpp - TRaX target descriptions -------------------===//

#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "MCTargetDesc/TRaXELFStreamer.h"
#include "MCTargetDesc/TRaXInstPrinter.h"
#include "MCTargetDesc/TRaXMCAsmInfo.h"
#include "TargetInfo/TRaXTargetInfo.h"
#include "llvm/MC/MCDwarf.h"
#include "llvm/MC/MCInstrAnalysis.h"
#include "llvm/MC/MCInstrInfo.h"
#include "llvm/MC/MCRegisterInfo.h"
#include "llvm/MC/MCSubtargetInfo.h"
#include "llvm/MC/TargetRegistry.h"

#define GET_INSTRINFO_MC_DESC
#define ENABLE_INSTR_PREDICATE_VERIFIER
#include "TRaXGenInstrInfo.inc"

#define GET_SUBTARGETINFO_MC_DESC
#include "TRaXGenSubtargetInfo.inc"

#define GET_REGINFO_MC_DESC
#include "TRaXGenRegisterInfo.inc"

using namespace llvm;

static MCInstrInfo *createTRaXMCInstrInfo() {
  auto *X = new MCInstrInfo();
  InitTRaXMCInstrInfo(X);
  return X;
}

static MCRegisterInfo *createTRaXMCRegisterInfo(const Triple &TT) {
  auto *X = new MCRegisterInfo();
  InitTRaXMCRegisterInfo(X, TRaX::R1);
  return X;
}

static MCSubtargetInfo *createTRaXMCSubtargetInfo(const Triple &TT,
                                                  StringRef CPU, StringRef FS) {
  if (CPU.empty())
    CPU = "generic";
  return createTRaXMCSubtargetInfoImpl(TT, CPU, /*TuneCPU=*/CPU, FS);
}

static MCAsmInfo *createTRaXMCAsmInfo(const MCRegisterInfo &MRI,
                                      const Triple &TT,
                                      const MCTargetOptions &Options) {
  MCAsmInfo *MAI = new TRaXMCAsmInfo(TT);
  // The CFA at function entry is sp + 0.
  unsigned SP = MRI.getDwarfRegNum(TRaX::R2, true);
  MAI->addInitialFrameState(MCCFIInstruction::cfiDefCfa(nullptr, SP, 0));
  return MAI;
}

static MCInstPrinter *createTRaXMCInstPrinter(const Triple &T,
                                              unsigned SyntaxVariant,
                                              const MCAsmInfo &MAI,
                                              const MCInstrInfo &MII,
                                              const MCRegisterInfo &MRI) {
  return new TRaXInstPrinter(MAI, MII, MRI);
}

namespace {
/// Branch and jump targets for disassemblers: pc + 4 * imm.
class TRaXMCInstrAnalysis : public MCInstrAnalysis {
public:
  explicit TRaXMCInstrAnalysis(const MCInstrInfo *Info) : MCInstrAnalysis(Info) {}

  bool evaluateBranch(const MCInst &Inst, uint64_t Addr, uint64_t Size,
                      uint64_t &Target) const override {
    unsigned Opc = Inst.getOpcode();
    unsigned Last = Inst.getNumOperands();
    if (Last == 0 || !Inst.getOperand(Last - 1).isImm())
      return false;
    if (Opc == TRaX::JAL || Info->get(Opc).isConditionalBranch()) {
      Target = (Addr + 4 * Inst.getOperand(Last - 1).getImm()) & 0xffffffffu;
      return true;
    }
    return false;
  }
};
} // namespace

static MCInstrAnalysis *createTRaXInstrAnalysis(const MCInstrInfo *Info) {
  return new TRaXMCInstrAnalysis(Info);
}

extern "C" LLVM_EXTERNAL_VISIBILITY void LLVMInitializeTRaXTargetMC() {
  Target &T = getTheTRaXTarget();
  TargetRegistry::RegisterMCAsmInfo(T, createTRaXMCAsmInfo);
  TargetRegistry::RegisterMCInstrInfo(T, createTRaXMCInstrInfo);
  TargetRegistry::RegisterMCRegInfo(T, createTRaXMCRegisterInfo);
  TargetRegistry::RegisterMCSubtargetInfo(T, createTRaXMCSubtargetInfo);
  TargetRegistry::RegisterMCInstPrinter(T, createTRaXMCInstPrinter);
  TargetRegistry::RegisterMCCodeEmitter(T, createTRaXMCCodeEmitter);
  TargetRegistry::RegisterMCAsmBackend(T, createTRaXAsmBackend);
  TargetRegistry::RegisterELFStreamer(T, createTRaXELFStreamer);
  TargetRegistry::RegisterMCInstrAnalysis(T, createTRaXInstrAnalysis);
}
