//===-- TRaXInstrInfo.h - TRaX instruction information ----------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAXINSTRINFO_H
#define LLVM_LIB_TARGET_TRAX_TRAXINSTRINFO_H

#include "TRaXRegisterInfo.h"
#include "llvm/CodeGen/TargetInstrInfo.h"

#define GET_INSTRINFO_HEADER
#include "TRaXGenInstrInfo.inc"

namespace llvm {
class TRaXSubtarget;

class TRaXInstrInfo : public TRaXGenInstrInfo {
  const TRaXRegisterInfo RI;

public:
  explicit TRaXInstrInfo(const TRaXSubtarget &STI);

  const TRaXRegisterInfo &getRegisterInfo() const { return RI; }

  void copyPhysReg(MachineBasicBlock &MBB, MachineBasicBlock::iterator MI,
                   const DebugLoc &DL, MCRegister DestReg, MCRegister SrcReg,
                   bool KillSrc) const override;
  void storeRegToStackSlot(MachineBasicBlock &MBB,
                           MachineBasicBlock::iterator MI, Register SrcReg,
                           bool IsKill, int FrameIndex,
                           const TargetRegisterClass *RC,
                           const TargetRegisterInfo *TRI,
                           Register VReg) const override;
  void loadRegFromStackSlot(MachineBasicBlock &MBB,
                            MachineBasicBlock::iterator MI, Register DestReg,
                            int FrameIndex, const TargetRegisterClass *RC,
                            const TargetRegisterInfo *TRI,
                            Register VReg) const override;
  Register isLoadFromStackSlot(const MachineInstr &MI,
                               int &FrameIndex) const override;
  Register isStoreToStackSlot(const MachineInstr &MI,
                              int &FrameIndex) const override;
  bool isAsCheapAsAMove(const MachineInstr &MI) const override;
  bool shouldSink(const MachineInstr &MI) const override;

  // Branches: Cond is {branch opcode, rs1, rs2}.
  bool analyzeBranch(MachineBasicBlock &MBB, MachineBasicBlock *&TBB,
                     MachineBasicBlock *&FBB,
                     SmallVectorImpl<MachineOperand> &Cond,
                     bool AllowModify) const override;
  unsigned insertBranch(MachineBasicBlock &MBB, MachineBasicBlock *TBB,
                        MachineBasicBlock *FBB, ArrayRef<MachineOperand> Cond,
                        const DebugLoc &DL, int *BytesAdded) const override;
  unsigned removeBranch(MachineBasicBlock &MBB,
                        int *BytesRemoved) const override;
  bool
  reverseBranchCondition(SmallVectorImpl<MachineOperand> &Cond) const override;
  MachineBasicBlock *getBranchDestBlock(const MachineInstr &MI) const override;
  bool isBranchOffsetInRange(unsigned BranchOpc,
                             int64_t BrOffset) const override;
  /// A jump beyond jal's reach: lui/addi of the target's address into a scavenged
  /// register, then jalr.
  void insertIndirectBranch(MachineBasicBlock &MBB, MachineBasicBlock &NewDestBB,
                            MachineBasicBlock &RestoreBB, const DebugLoc &DL,
                            int64_t BrOffset, RegScavenger *RS) const override;

  unsigned getInstSizeInBytes(const MachineInstr &MI) const override;

  /// DstReg = Value, in one or two instructions (addi / lui / lui + addi).
  void materializeConstant(MachineBasicBlock &MBB, MachineBasicBlock::iterator MI,
                           const DebugLoc &DL, Register DstReg, int64_t Value,
                           MachineInstr::MIFlag Flag = MachineInstr::NoFlags) const;
  /// DstReg = SrcReg + Value, through a scratch register when Value does not fit.
  void adjustReg(MachineBasicBlock &MBB, MachineBasicBlock::iterator MI,
                 const DebugLoc &DL, Register DstReg, Register SrcReg,
                 int64_t Value, MachineInstr::MIFlag Flag) const;

  /// The conditional branch testing the opposite condition.
  static unsigned invertBranch(unsigned Opc);
};

} // namespace llvm

#endif
