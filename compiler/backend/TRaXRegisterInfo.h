//===-- TRaXRegisterInfo.h - TRaX register information ----------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAXREGISTERINFO_H
#define LLVM_LIB_TARGET_TRAX_TRAXREGISTERINFO_H

#include "llvm/CodeGen/TargetRegisterInfo.h"

#define GET_REGINFO_HEADER
#include "TRaXGenRegisterInfo.inc"

namespace llvm {

struct TRaXRegisterInfo : public TRaXGenRegisterInfo {
  TRaXRegisterInfo();

  const MCPhysReg *getCalleeSavedRegs(const MachineFunction *MF) const override;
  const uint32_t *getCallPreservedMask(const MachineFunction &MF,
                                       CallingConv::ID CC) const override;
  BitVector getReservedRegs(const MachineFunction &MF) const override;

  // Frames beyond the 14-bit offset need a scratch register for the address.
  bool requiresRegisterScavenging(const MachineFunction &MF) const override {
    return true;
  }
  bool requiresFrameIndexScavenging(const MachineFunction &MF) const override {
    return true;
  }
  // Live-ins after register allocation let branch relaxation scavenge the register of a
  // far jump (TRaXInstrInfo::insertIndirectBranch).
  bool trackLivenessAfterRegAlloc(const MachineFunction &MF) const override {
    return true;
  }

  bool eliminateFrameIndex(MachineBasicBlock::iterator MI, int SPAdj,
                           unsigned FIOperandNum,
                           RegScavenger *RS = nullptr) const override;

  Register getFrameRegister(const MachineFunction &MF) const override;
};

} // namespace llvm

#endif
