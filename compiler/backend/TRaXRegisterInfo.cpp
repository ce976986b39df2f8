//===-- TRaXRegisterInfo.cpp - TRaX register information ------------------===//

#include "TRaXRegisterInfo.h"
#include "TRaX.h"
#include "TRaXFrameLowering.h"
#include "TRaXInstrInfo.h"
#include "TRaXSubtarget.h"
#include "llvm/CodeGen/MachineFrameInfo.h"
#include "llvm/CodeGen/MachineFunction.h"
#include "llvm/CodeGen/MachineInstrBuilder.h"
#include "llvm/CodeGen/MachineRegisterInfo.h"
#include "llvm/CodeGen/RegisterScavenging.h"

#define GET_REGINFO_TARGET_DESC
#include "TRaXGenRegisterInfo.inc"

using namespace llvm;

TRaXRegisterInfo::TRaXRegisterInfo() : TRaXGenRegisterInfo(TRaX::R1) {}

const MCPhysReg *
TRaXRegisterInfo::getCalleeSavedRegs(const MachineFunction *MF) const {
  return CSR_TRaX_SaveList;
}

const uint32_t *TRaXRegisterInfo::getCallPreservedMask(const MachineFunction &MF,
                                                       CallingConv::ID) const {
  return CSR_TRaX_RegMask;
}

BitVector TRaXRegisterInfo::getReservedRegs(const MachineFunction &MF) const {
  BitVector Reserved(getNumRegs());
  Reserved.set(TRaX::R0); // zero
  Reserved.set(TRaX::R2); // sp
  if (MF.getSubtarget().getFrameLowering()->hasFP(MF))
    Reserved.set(TRaX::R3); // fp
  return Reserved;
}

Register TRaXRegisterInfo::getFrameRegister(const MachineFunction &MF) const {
  return MF.getSubtarget().getFrameLowering()->hasFP(MF) ? TRaX::R3 : TRaX::R2;
}

// Every instruction that takes a frame index has the byte offset right after it
// (loads `rd, rs1, imm`, stores `rs2, rs1, imm`, addi `rd, rs1, imm`).
bool TRaXRegisterInfo::eliminateFrameIndex(MachineBasicBlock::iterator II,
                                           int SPAdj, unsigned FIOperandNum,
                                           RegScavenger *RS) const {
  MachineInstr &MI = *II;
  MachineBasicBlock &MBB = *MI.getParent();
  MachineFunction &MF = *MBB.getParent();
  const auto &TFI = *static_cast<const TRaXFrameLowering *>(
      MF.getSubtarget().getFrameLowering());
  const auto &TII =
      *static_cast<const TRaXInstrInfo *>(MF.getSubtarget().getInstrInfo());
  DebugLoc DL = MI.getDebugLoc();

  int FI = MI.getOperand(FIOperandNum).getIndex();
  Register FrameReg;
  int64_t Offset = TFI.getFrameIndexReference(MF, FI, FrameReg).getFixed() +
                   MI.getOperand(FIOperandNum + 1).getImm();
  if (FrameReg == TRaX::R2)
    Offset += SPAdj;

  if (!isInt<14>(Offset)) {
    // Too far for the immediate: form the address in a scavenged register.
    MachineRegisterInfo &MRI = MF.getRegInfo();
    Register Scratch = MRI.createVirtualRegister(&TRaX::GPRRegClass);
    TII.materializeConstant(MBB, II, DL, Scratch, Offset);
    BuildMI(MBB, II, DL, TII.get(TRaX::ADD), Scratch)
        .addReg(Scratch, RegState::Kill)
        .addReg(FrameReg);
    FrameReg = Scratch;
    Offset = 0;
    MI.getOperand(FIOperandNum).ChangeToRegister(FrameReg, false, false, true);
  } else {
    MI.getOperand(FIOperandNum).ChangeToRegister(FrameReg, false);
  }
  MI.getOperand(FIOperandNum + 1).ChangeToImmediate(Offset);
  return false;
}
