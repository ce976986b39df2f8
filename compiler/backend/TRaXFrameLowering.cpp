//===-- TRaXFrameLowering.cpp - TRaX stack frames -------------------------===//

#include "TRaXFrameLowering.h"
#include "TRaX.h"
#include "TRaXInstrInfo.h"
#include "TRaXMachineFunctionInfo.h"
#include "TRaXSubtarget.h"
#include "llvm/CodeGen/MachineFrameInfo.h"
#include "llvm/CodeGen/MachineFunction.h"
#include "llvm/CodeGen/MachineInstrBuilder.h"
#include "llvm/CodeGen/MachineRegisterInfo.h"
#include "llvm/CodeGen/RegisterScavenging.h"
#include "llvm/CodeGen/TargetRegisterInfo.h"
#include "llvm/MC/MCContext.h"
#include "llvm/MC/MCDwarf.h"
#include "llvm/Target/TargetMachine.h"
#include "llvm/Target/TargetOptions.h"

using namespace llvm;

bool TRaXFrameLowering::hasFP(const MachineFunction &MF) const {
  const MachineFrameInfo &MFI = MF.getFrameInfo();
  return MF.getTarget().Options.DisableFramePointerElim(MF) ||
         MFI.hasVarSizedObjects() || MFI.isFrameAddressTaken();
}

// Without variable-sized objects, the outgoing-argument area is part of the frame and
// sp does not move around calls.
bool TRaXFrameLowering::hasReservedCallFrame(const MachineFunction &MF) const {
  return !MF.getFrameInfo().hasVarSizedObjects();
}

MachineBasicBlock::iterator TRaXFrameLowering::eliminateCallFramePseudoInstr(
    MachineFunction &MF, MachineBasicBlock &MBB,
    MachineBasicBlock::iterator I) const {
  if (!hasReservedCallFrame(MF)) {
    int64_t Amount = I->getOperand(0).getImm();
    if (Amount != 0) {
      Amount = alignTo(Amount, getStackAlign());
      if (I->getOpcode() == TRaX::ADJCALLSTACKDOWN)
        Amount = -Amount;
      STI.getInstrInfo()->adjustReg(MBB, I, I->getDebugLoc(), TRaX::R2,
                                    TRaX::R2, Amount, MachineInstr::NoFlags);
    }
  }
  return MBB.erase(I);
}

uint64_t TRaXFrameLowering::frameSize(const MachineFunction &MF) const {
  const MachineFrameInfo &MFI = MF.getFrameInfo();
  uint64_t Size = MFI.getStackSize();
  return alignTo(Size, getStackAlign());
}

// Shrink-wrapping moves the prologue and epilogue off the paths that need no frame
// (a 64-bit division's fast path leaves without saving ra). Not with debug
// information, whose call-frame information describes one prologue at entry and an
// epilogue just before each return; not for a frame whose offsets need a scratch
// register or the scavenger's emergency slot (the frame must exist to spill it);
// not for code large enough that a far jump may borrow s27 through its frame slot.
bool TRaXFrameLowering::enableShrinkWrapping(const MachineFunction &MF) const {
  if (MF.getFunction().getSubprogram() ||
      !isInt<13>(MF.getFrameInfo().estimateStackSize(MF)))
    return false;
  const TRaXInstrInfo &TII = *STI.getInstrInfo();
  uint64_t CodeSize = 0;
  for (const MachineBasicBlock &MBB : MF)
    for (const MachineInstr &MI : MBB)
      CodeSize += TII.getInstSizeInBytes(MI);
  return CodeSize < (uint64_t(1) << 19); // well below the 1 MiB of the s27 slot
}

void TRaXFrameLowering::emitPrologue(MachineFunction &MF,
                                     MachineBasicBlock &MBB) const {
  MachineFrameInfo &MFI = MF.getFrameInfo();
  const TRaXInstrInfo &TII = *STI.getInstrInfo();
  MachineBasicBlock::iterator MBBI = MBB.begin();
  DebugLoc DL;

  uint64_t StackSize = frameSize(MF);
  MFI.setStackSize(StackSize);
  if (StackSize == 0 && !hasFP(MF))
    return;

  TII.adjustReg(MBB, MBBI, DL, TRaX::R2, TRaX::R2, -int64_t(StackSize),
                MachineInstr::FrameSetup);

  // Call-frame information for debuggers (.debug_frame with -g): the CFA is the incoming
  // sp, and each callee-saved register (ra included) is saved at its slot below it. Only for
  // functions with debug information: CFI instructions are scheduling boundaries, and code
  // without -g must stay as it was.
  if (MF.getFunction().getSubprogram()) {
    const MCRegisterInfo *MRI = MF.getContext().getRegisterInfo();
    auto emitCFI = [&](const MCCFIInstruction &Inst) {
      unsigned Index = MF.addFrameInst(Inst);
      BuildMI(MBB, MBBI, DL, TII.get(TargetOpcode::CFI_INSTRUCTION))
          .addCFIIndex(Index)
          .setMIFlag(MachineInstr::FrameSetup);
    };
    if (StackSize)
      emitCFI(MCCFIInstruction::cfiDefCfaOffset(nullptr, int64_t(StackSize)));
    MachineBasicBlock::iterator AfterSaves = MBBI;
    std::advance(AfterSaves, MFI.getCalleeSavedInfo().size());
    for (const CalleeSavedInfo &I : MFI.getCalleeSavedInfo()) {
      unsigned Reg = MRI->getDwarfRegNum(I.getReg(), true);
      unsigned Index = MF.addFrameInst(MCCFIInstruction::createOffset(
          nullptr, Reg, MFI.getObjectOffset(I.getFrameIdx())));
      BuildMI(MBB, AfterSaves, DL, TII.get(TargetOpcode::CFI_INSTRUCTION))
          .addCFIIndex(Index)
          .setMIFlag(MachineInstr::FrameSetup);
    }
  }

  if (hasFP(MF)) {
    // fp = incoming sp, after the callee-saved stores (which save the caller's fp).
    std::advance(MBBI, MFI.getCalleeSavedInfo().size());
    TII.adjustReg(MBB, MBBI, DL, TRaX::R3, TRaX::R2, int64_t(StackSize),
                  MachineInstr::FrameSetup);
  }
}

void TRaXFrameLowering::emitEpilogue(MachineFunction &MF,
                                     MachineBasicBlock &MBB) const {
  MachineFrameInfo &MFI = MF.getFrameInfo();
  const TRaXInstrInfo &TII = *STI.getInstrInfo();
  MachineBasicBlock::iterator MBBI = MBB.getFirstTerminator();
  DebugLoc DL = MBBI != MBB.end() ? MBBI->getDebugLoc() : DebugLoc();

  uint64_t StackSize = frameSize(MF);
  if (StackSize == 0 && !hasFP(MF))
    return;

  if (MFI.hasVarSizedObjects()) {
    // sp moved: recover it from fp before the callee-saved loads use it.
    MachineBasicBlock::iterator FirstRestore = MBBI;
    std::advance(FirstRestore, -int(MFI.getCalleeSavedInfo().size()));
    TII.adjustReg(MBB, FirstRestore, DL, TRaX::R2, TRaX::R3, -int64_t(StackSize),
                  MachineInstr::FrameDestroy);
  }
  TII.adjustReg(MBB, MBBI, DL, TRaX::R2, TRaX::R2, int64_t(StackSize),
                MachineInstr::FrameDestroy);
}

StackOffset TRaXFrameLowering::getFrameIndexReference(const MachineFunction &MF,
                                                      int FI,
                                                      Register &FrameReg) const {
  const MachineFrameInfo &MFI = MF.getFrameInfo();
  // Object offsets are relative to the incoming sp (= fp).
  int64_t Offset = MFI.getObjectOffset(FI) - getOffsetOfLocalArea() +
                   MFI.getOffsetAdjustment();
  // Callee-saved slots are written before fp is set and read after sp is
  // restored, so they are always addressed from sp.
  bool IsCalleeSavedSlot =
      llvm::any_of(MFI.getCalleeSavedInfo(), [FI](const CalleeSavedInfo &I) {
        return I.getFrameIdx() == FI;
      });
  if (hasFP(MF) && MFI.hasVarSizedObjects() && !IsCalleeSavedSlot) {
    FrameReg = TRaX::R3;
    return StackOffset::getFixed(Offset);
  }
  FrameReg = TRaX::R2;
  return StackOffset::getFixed(Offset + int64_t(frameSize(MF)));
}

void TRaXFrameLowering::determineCalleeSaves(MachineFunction &MF,
                                             BitVector &SavedRegs,
                                             RegScavenger *RS) const {
  TargetFrameLowering::determineCalleeSaves(MF, SavedRegs, RS);
  if (hasFP(MF))
    SavedRegs.set(TRaX::R3);
}

// Slots for the register scavenger go next to the register that addresses the
// frame: sp, unless variable-sized objects make it fp (= the incoming sp).
bool TRaXFrameLowering::allocateScavengingFrameIndexesNearIncomingSP(
    const MachineFunction &MF) const {
  return hasFP(MF) && MF.getFrameInfo().hasVarSizedObjects();
}

// A frame whose far end the 14-bit offset cannot reach may need a scratch
// register anywhere; give the scavenger an emergency slot near sp. A function
// so large that a jump may exceed jal's +-2 MiB gets a slot for the register
// such a jump borrows when none is free (TRaXInstrInfo::insertIndirectBranch);
// half the reach, as branch relaxation can still grow the code.
void TRaXFrameLowering::processFunctionBeforeFrameFinalized(
    MachineFunction &MF, RegScavenger *RS) const {
  MachineFrameInfo &MFI = MF.getFrameInfo();
  const TargetRegisterInfo &TRI = *MF.getSubtarget().getRegisterInfo();
  const TargetInstrInfo &TII = *MF.getSubtarget().getInstrInfo();
  const TargetRegisterClass &RC = TRaX::GPRRegClass;
  uint64_t CodeSize = 0;
  for (const MachineBasicBlock &MBB : MF)
    for (const MachineInstr &MI : MBB)
      CodeSize += TII.getInstSizeInBytes(MI);
  if (CodeSize >= (uint64_t(1) << 20)) {
    int FI = MFI.CreateStackObject(TRI.getSpillSize(RC), TRI.getSpillAlign(RC),
                                   false);
    MF.getInfo<TRaXMachineFunctionInfo>()->setBranchRelaxationScratchFrameIndex(
        FI);
    // Placed near sp; the scavenger's own uses and a far jump's never overlap.
    if (RS)
      RS->addScavengingFrameIndex(FI);
  }
  if (!RS || isInt<13>(MFI.estimateStackSize(MF)))
    return;
  int FI = MFI.CreateStackObject(TRI.getSpillSize(RC), TRI.getSpillAlign(RC),
                                 false);
  RS->addScavengingFrameIndex(FI);
}
