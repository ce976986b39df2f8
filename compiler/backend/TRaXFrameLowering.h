//===-- TRaXFrameLowering.h - TRaX stack frames -----------------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAXFRAMELOWERING_H
#define LLVM_LIB_TARGET_TRAX_TRAXFRAMELOWERING_H

#include "llvm/CodeGen/TargetFrameLowering.h"
#include "llvm/Support/TypeSize.h"

namespace llvm {
class TRaXSubtarget;

/// The stack grows down from the top of the thread's local store; sp stays 16-byte
/// aligned. The frame is [incoming sp - size, incoming sp); fp (when needed) holds
/// the incoming sp.
class TRaXFrameLowering : public TargetFrameLowering {
  const TRaXSubtarget &STI;

public:
  explicit TRaXFrameLowering(const TRaXSubtarget &STI)
      : TargetFrameLowering(StackGrowsDown, Align(16), 0, Align(16)), STI(STI) {}

  void emitPrologue(MachineFunction &MF, MachineBasicBlock &MBB) const override;
  void emitEpilogue(MachineFunction &MF, MachineBasicBlock &MBB) const override;

  bool hasFP(const MachineFunction &MF) const override;
  bool hasReservedCallFrame(const MachineFunction &MF) const override;
  MachineBasicBlock::iterator
  eliminateCallFramePseudoInstr(MachineFunction &MF, MachineBasicBlock &MBB,
                                MachineBasicBlock::iterator I) const override;

  StackOffset getFrameIndexReference(const MachineFunction &MF, int FI,
                                     Register &FrameReg) const override;

  void determineCalleeSaves(MachineFunction &MF, BitVector &SavedRegs,
                            RegScavenger *RS) const override;
  bool allocateScavengingFrameIndexesNearIncomingSP(
      const MachineFunction &MF) const override;
  void processFunctionBeforeFrameFinalized(MachineFunction &MF,
                                           RegScavenger *RS) const override;
  bool enableShrinkWrapping(const MachineFunction &MF) const override;

private:
  uint64_t frameSize(const MachineFunction &MF) const;
};

} // namespace llvm

#endif
