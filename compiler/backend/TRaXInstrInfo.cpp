//===-- TRaXInstrInfo.cpp - TRaX instruction information ------------------===//

#include "TRaXInstrInfo.h"
#include "MCTargetDesc/TRaXBaseInfo.h"
#include "TRaX.h"
#include "TRaXMachineFunctionInfo.h"
#include "TRaXSubtarget.h"
#include "llvm/ADT/STLExtras.h"
#include "llvm/ADT/SmallPtrSet.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/CodeGen/MachineFrameInfo.h"
#include "llvm/CodeGen/MachineInstrBuilder.h"
#include "llvm/CodeGen/MachineMemOperand.h"
#include "llvm/CodeGen/MachineRegisterInfo.h"
#include "llvm/CodeGen/RegisterScavenging.h"
#include "llvm/IR/DiagnosticInfo.h"
#include "llvm/IR/Function.h"
#include "llvm/MC/MCAsmInfo.h"
#include "llvm/Support/ErrorHandling.h"
#include "llvm/Target/TargetMachine.h"

#define GET_INSTRINFO_CTOR_DTOR
#include "TRaXGenInstrInfo.inc"

using namespace llvm;

TRaXInstrInfo::TRaXInstrInfo(const TRaXSubtarget &STI)
    : TRaXGenInstrInfo(TRaX::ADJCALLSTACKDOWN, TRaX::ADJCALLSTACKUP) {}

void TRaXInstrInfo::copyPhysReg(MachineBasicBlock &MBB,
                                MachineBasicBlock::iterator MI,
                                const DebugLoc &DL, MCRegister DestReg,
                                MCRegister SrcReg, bool KillSrc) const {
  // `mv rd, rs` is `addi rd, rs, 0`.
  BuildMI(MBB, MI, DL, get(TRaX::ADDI), DestReg)
      .addReg(SrcReg, getKillRegState(KillSrc))
      .addImm(0);
}

static MachineMemOperand *frameMemOperand(MachineBasicBlock &MBB, int FI,
                                          MachineMemOperand::Flags Flags) {
  MachineFunction &MF = *MBB.getParent();
  MachineFrameInfo &MFI = MF.getFrameInfo();
  return MF.getMachineMemOperand(MachinePointerInfo::getFixedStack(MF, FI), Flags,
                                 MFI.getObjectSize(FI), MFI.getObjectAlign(FI));
}

void TRaXInstrInfo::storeRegToStackSlot(
    MachineBasicBlock &MBB, MachineBasicBlock::iterator MI, Register SrcReg,
    bool IsKill, int FI, const TargetRegisterClass *RC,
    const TargetRegisterInfo *TRI, Register VReg) const {
  DebugLoc DL = MI != MBB.end() ? MI->getDebugLoc() : DebugLoc();
  BuildMI(MBB, MI, DL, get(TRaX::SW))
      .addReg(SrcReg, getKillRegState(IsKill))
      .addFrameIndex(FI)
      .addImm(0)
      .addMemOperand(frameMemOperand(MBB, FI, MachineMemOperand::MOStore));
}

void TRaXInstrInfo::loadRegFromStackSlot(
    MachineBasicBlock &MBB, MachineBasicBlock::iterator MI, Register DestReg,
    int FI, const TargetRegisterClass *RC, const TargetRegisterInfo *TRI,
    Register VReg) const {
  DebugLoc DL = MI != MBB.end() ? MI->getDebugLoc() : DebugLoc();
  BuildMI(MBB, MI, DL, get(TRaX::LW), DestReg)
      .addFrameIndex(FI)
      .addImm(0)
      .addMemOperand(frameMemOperand(MBB, FI, MachineMemOperand::MOLoad));
}

Register TRaXInstrInfo::isLoadFromStackSlot(const MachineInstr &MI,
                                            int &FrameIndex) const {
  if (MI.getOpcode() == TRaX::LW && MI.getOperand(1).isFI() &&
      MI.getOperand(2).isImm() && MI.getOperand(2).getImm() == 0) {
    FrameIndex = MI.getOperand(1).getIndex();
    return MI.getOperand(0).getReg();
  }
  return Register();
}

Register TRaXInstrInfo::isStoreToStackSlot(const MachineInstr &MI,
                                           int &FrameIndex) const {
  if (MI.getOpcode() == TRaX::SW && MI.getOperand(1).isFI() &&
      MI.getOperand(2).isImm() && MI.getOperand(2).getImm() == 0) {
    FrameIndex = MI.getOperand(1).getIndex();
    return MI.getOperand(0).getReg();
  }
  return Register();
}

// A copy of zero, directly or through copies of virtual registers (a PHI's
// constant operand is a copy of a copy of r0).
static bool isCopyOfZero(const MachineInstr &MI) {
  const MachineRegisterInfo &MRI = MI.getMF()->getRegInfo();
  const MachineInstr *Def = &MI;
  for (unsigned Depth = 0; Def && Def->isCopy() && Depth < 4; ++Depth) {
    Register Src = Def->getOperand(1).getReg();
    if (Src == TRaX::R0)
      return true;
    if (!Src.isVirtual())
      return false;
    Def = MRI.getUniqueVRegDef(Src);
  }
  return false;
}

// Whether block B is in a cycle: control can come back to it.
static bool inCycle(const MachineBasicBlock *B) {
  SmallPtrSet<const MachineBasicBlock *, 32> Seen;
  SmallVector<const MachineBasicBlock *, 32> Work(B->succ_begin(),
                                                  B->succ_end());
  while (!Work.empty()) {
    const MachineBasicBlock *X = Work.pop_back_val();
    if (X == B)
      return true;
    if (Seen.insert(X).second)
      append_range(Work, X->successors());
  }
  return false;
}

bool TRaXInstrInfo::shouldSink(const MachineInstr &MI) const {
  // MachineSink splits a critical edge to sink a copy of zero feeding a PHI
  // from this block: a new block, so a jump or a duplicated return, two
  // instructions to save one. Outside loops (where each block runs at most once
  // per call, so at most one instruction is saved at run time) that pays only
  // when several edges bring zero into the same PHI (their blocks are identical
  // and tail merging folds them into one); otherwise the zero stays where it
  // is.
  if (!isCopyOfZero(MI) || !MI.getOperand(0).getReg().isVirtual())
    return true;
  const MachineRegisterInfo &MRI = MI.getMF()->getRegInfo();
  Register Dst = MI.getOperand(0).getReg();
  if (!MRI.hasOneNonDBGUse(Dst))
    return true;
  const MachineInstr &Use = *MRI.use_nodbg_operands(Dst).begin()->getParent();
  if (!Use.isPHI())
    return true;
  // Only the split edge is at stake when the copy already sits in the
  // predecessor the PHI names; from farther up, sinking shortens its live range
  // for free.
  unsigned OpNo = MRI.use_nodbg_operands(Dst).begin()->getOperandNo();
  if (Use.getOperand(OpNo + 1).getMBB() != MI.getParent())
    return true;
  // In a loop the split block runs only when its edge is taken, the copy every
  // iteration: MachineSink's edge-probability rule decides there.
  if (inCycle(MI.getParent()))
    return true;
  unsigned Zeros = 0;
  for (unsigned I = 1, E = Use.getNumOperands(); I < E; I += 2) {
    const MachineOperand &In = Use.getOperand(I);
    if (!In.isReg() || !In.getReg().isVirtual())
      continue;
    const MachineInstr *Def = MRI.getUniqueVRegDef(In.getReg());
    Zeros += Def && isCopyOfZero(*Def);
  }
  return Zeros > 1;
}

bool TRaXInstrInfo::isAsCheapAsAMove(const MachineInstr &MI) const {
  switch (MI.getOpcode()) {
  case TRaX::ADDI:
  case TRaX::ORI:
  case TRaX::XORI:
    // A constant, a copy, or a frame address.
    return (MI.getOperand(1).isReg() && MI.getOperand(1).getReg() == TRaX::R0) ||
           (MI.getOperand(2).isImm() && MI.getOperand(2).getImm() == 0);
  case TRaX::LUI:
    return true;
  default:
    return MI.isAsCheapAsAMove();
  }
}

static bool isCondBranch(unsigned Opc) {
  switch (Opc) {
  case TRaX::BEQ:
  case TRaX::BNE:
  case TRaX::BLT:
  case TRaX::BGE:
  case TRaX::BLTU:
  case TRaX::BGEU:
    return true;
  default:
    return false;
  }
}

unsigned TRaXInstrInfo::invertBranch(unsigned Opc) {
  switch (Opc) {
  case TRaX::BEQ:
    return TRaX::BNE;
  case TRaX::BNE:
    return TRaX::BEQ;
  case TRaX::BLT:
    return TRaX::BGE;
  case TRaX::BGE:
    return TRaX::BLT;
  case TRaX::BLTU:
    return TRaX::BGEU;
  case TRaX::BGEU:
    return TRaX::BLTU;
  default:
    llvm_unreachable("not a conditional branch");
  }
}

static void parseCondBranch(MachineInstr &MI, MachineBasicBlock *&Target,
                            SmallVectorImpl<MachineOperand> &Cond) {
  Target = MI.getOperand(2).getMBB();
  Cond.push_back(MachineOperand::CreateImm(MI.getOpcode()));
  Cond.push_back(MI.getOperand(0));
  Cond.push_back(MI.getOperand(1));
}

bool TRaXInstrInfo::analyzeBranch(MachineBasicBlock &MBB,
                                  MachineBasicBlock *&TBB,
                                  MachineBasicBlock *&FBB,
                                  SmallVectorImpl<MachineOperand> &Cond,
                                  bool AllowModify) const {
  TBB = FBB = nullptr;
  Cond.clear();

  MachineBasicBlock::iterator I = MBB.getLastNonDebugInstr();
  if (I == MBB.end() || !isUnpredicatedTerminator(*I))
    return false; // falls through

  // Count the terminators; only "[cond] [uncond]" is understood.
  MachineBasicBlock::iterator FirstUncondOrIndirect = MBB.end();
  int NumTerminators = 0;
  for (auto J = I.getReverse(); J != MBB.rend() && isUnpredicatedTerminator(*J);
       ++J) {
    ++NumTerminators;
    if (J->getDesc().isUnconditionalBranch() || J->getDesc().isIndirectBranch())
      FirstUncondOrIndirect = J.getReverse();
  }
  // Anything after the first unconditional branch is dead.
  if (AllowModify && FirstUncondOrIndirect != MBB.end()) {
    while (std::next(FirstUncondOrIndirect) != MBB.end()) {
      std::next(FirstUncondOrIndirect)->eraseFromParent();
      --NumTerminators;
    }
    I = FirstUncondOrIndirect;
  }

  if (I->getDesc().isIndirectBranch() || I->isReturn() || I->isCall())
    return true;
  if (NumTerminators > 2)
    return true;

  if (NumTerminators == 1) {
    if (I->getOpcode() == TRaX::PseudoBR) {
      TBB = I->getOperand(0).getMBB();
      return false;
    }
    if (isCondBranch(I->getOpcode())) {
      parseCondBranch(*I, TBB, Cond);
      return false;
    }
    return true; // halt and friends
  }

  // Two terminators: conditional then unconditional.
  MachineBasicBlock::iterator Prev = std::prev(I);
  if (isCondBranch(Prev->getOpcode()) && I->getOpcode() == TRaX::PseudoBR) {
    parseCondBranch(*Prev, TBB, Cond);
    FBB = I->getOperand(0).getMBB();
    return false;
  }
  return true;
}

unsigned TRaXInstrInfo::insertBranch(MachineBasicBlock &MBB,
                                     MachineBasicBlock *TBB,
                                     MachineBasicBlock *FBB,
                                     ArrayRef<MachineOperand> Cond,
                                     const DebugLoc &DL, int *BytesAdded) const {
  assert(TBB && "insertBranch needs a target");
  assert((Cond.size() == 3 || Cond.empty()) && "malformed branch condition");
  if (BytesAdded)
    *BytesAdded = 0;
  if (Cond.empty()) {
    BuildMI(&MBB, DL, get(TRaX::PseudoBR)).addMBB(TBB);
    if (BytesAdded)
      *BytesAdded = 4;
    return 1;
  }
  BuildMI(&MBB, DL, get(Cond[0].getImm()))
      .add(Cond[1])
      .add(Cond[2])
      .addMBB(TBB);
  if (BytesAdded)
    *BytesAdded = 4;
  if (!FBB)
    return 1;
  BuildMI(&MBB, DL, get(TRaX::PseudoBR)).addMBB(FBB);
  if (BytesAdded)
    *BytesAdded = 8;
  return 2;
}

unsigned TRaXInstrInfo::removeBranch(MachineBasicBlock &MBB,
                                     int *BytesRemoved) const {
  if (BytesRemoved)
    *BytesRemoved = 0;
  unsigned Count = 0;
  MachineBasicBlock::iterator I = MBB.getLastNonDebugInstr();
  while (I != MBB.end() &&
         (I->getOpcode() == TRaX::PseudoBR || isCondBranch(I->getOpcode()))) {
    I->eraseFromParent();
    ++Count;
    if (BytesRemoved)
      *BytesRemoved += 4;
    I = MBB.getLastNonDebugInstr();
  }
  return Count;
}

bool TRaXInstrInfo::reverseBranchCondition(
    SmallVectorImpl<MachineOperand> &Cond) const {
  assert(Cond.size() == 3 && "malformed branch condition");
  Cond[0].setImm(invertBranch(Cond[0].getImm()));
  return false;
}

MachineBasicBlock *
TRaXInstrInfo::getBranchDestBlock(const MachineInstr &MI) const {
  return MI.getOperand(MI.getNumExplicitOperands() - 1).getMBB();
}

bool TRaXInstrInfo::isBranchOffsetInRange(unsigned BranchOpc,
                                          int64_t BrOffset) const {
  if (BrOffset % 4)
    return false;
  if (BranchOpc == TRaX::PseudoBR)
    return isInt<20>(BrOffset / 4);
  return isInt<14>(BrOffset / 4);
}

void TRaXInstrInfo::insertIndirectBranch(MachineBasicBlock &MBB,
                                         MachineBasicBlock &DestBB,
                                         MachineBasicBlock &RestoreBB,
                                         const DebugLoc &DL, int64_t BrOffset,
                                         RegScavenger *RS) const {
  assert(RS && "branch relaxation needs the register scavenger");
  assert(MBB.empty() && "the far jump gets a block of its own");
  MachineFunction &MF = *MBB.getParent();
  MachineRegisterInfo &MRI = MF.getRegInfo();
  Register Scratch = MRI.createVirtualRegister(&TRaX::GPRRegClass);
  MachineInstr &Lui = *BuildMI(MBB, MBB.end(), DL, get(TRaX::LUI), Scratch)
                           .addMBB(&DestBB, TRaXII::MO_HI);
  BuildMI(MBB, MBB.end(), DL, get(TRaX::ADDI), Scratch)
      .addReg(Scratch, RegState::Kill)
      .addMBB(&DestBB, TRaXII::MO_LO);
  BuildMI(MBB, MBB.end(), DL, get(TRaX::PseudoBRIND))
      .addReg(Scratch, RegState::Kill);

  RS->enterBasicBlockEnd(MBB);
  Register Reg = RS->scavengeRegisterBackwards(TRaX::GPRRegClass,
                                               Lui.getIterator(),
                                               /*RestoreAfter=*/false, 0,
                                               /*AllowSpill=*/false);
  if (Reg) {
    MRI.replaceRegWith(Scratch, Reg);
    MRI.clearVirtRegs();
    RS->setRegUsed(Reg);
    return;
  }

  // Every register is live here: borrow s27, saving it in the slot that frame
  // lowering reserved for this; the jump goes to RestoreBB, which reloads it
  // before falling into DestBB (LLVM's BranchRelaxation places it there).
  Reg = TRaX::R63;
  MRI.replaceRegWith(Scratch, Reg);
  MRI.clearVirtRegs();
  int FI = MF.getInfo<TRaXMachineFunctionInfo>()
               ->getBranchRelaxationScratchFrameIndex();
  Register FrameReg;
  int64_t Offset = FI < 0 ? 0
                          : MF.getSubtarget()
                                .getFrameLowering()
                                ->getFrameIndexReference(MF, FI, FrameReg)
                                .getFixed();
  if (FI < 0 || !isInt<14>(Offset)) {
    MF.getFunction().getContext().diagnose(DiagnosticInfoUnsupported(
        MF.getFunction(),
        "a jump spans more than 512K instructions, no register is free for its "
        "address and no stack slot within reach can hold one",
        DL));
    return;
  }
  const TargetRegisterInfo *TRI = MF.getSubtarget().getRegisterInfo();
  storeRegToStackSlot(MBB, Lui.getIterator(), Reg, /*IsKill=*/true, FI,
                      &TRaX::GPRRegClass, TRI, Register());
  TRI->eliminateFrameIndex(std::prev(Lui.getIterator()), /*SPAdj=*/0,
                           /*FIOperandNum=*/1);
  Lui.getOperand(1).setMBB(&RestoreBB);
  std::next(Lui.getIterator())->getOperand(2).setMBB(&RestoreBB);
  loadRegFromStackSlot(RestoreBB, RestoreBB.end(), Reg, FI, &TRaX::GPRRegClass,
                       TRI, Register());
  TRI->eliminateFrameIndex(RestoreBB.back(), /*SPAdj=*/0, /*FIOperandNum=*/1);
}

unsigned TRaXInstrInfo::getInstSizeInBytes(const MachineInstr &MI) const {
  if (MI.isMetaInstruction())
    return 0;
  if (MI.isInlineAsm()) {
    const MachineFunction &MF = *MI.getParent()->getParent();
    return getInlineAsmLength(MI.getOperand(0).getSymbolName(),
                              *MF.getTarget().getMCAsmInfo());
  }
  return 4; // every instruction and pseudo becomes one word
}

void TRaXInstrInfo::materializeConstant(MachineBasicBlock &MBB,
                                        MachineBasicBlock::iterator MI,
                                        const DebugLoc &DL, Register DstReg,
                                        int64_t Value,
                                        MachineInstr::MIFlag Flag) const {
  if (isInt<14>(Value)) {
    BuildMI(MBB, MI, DL, get(TRaX::ADDI), DstReg)
        .addReg(TRaX::R0)
        .addImm(Value)
        .setMIFlag(Flag);
    return;
  }
  BuildMI(MBB, MI, DL, get(TRaX::LUI), DstReg)
      .addImm(TRaXII::hi20(Value))
      .setMIFlag(Flag);
  if (uint32_t Lo = TRaXII::lo12(Value))
    BuildMI(MBB, MI, DL, get(TRaX::ADDI), DstReg)
        .addReg(DstReg, RegState::Kill)
        .addImm(Lo)
        .setMIFlag(Flag);
}

void TRaXInstrInfo::adjustReg(MachineBasicBlock &MBB,
                              MachineBasicBlock::iterator MI, const DebugLoc &DL,
                              Register DstReg, Register SrcReg, int64_t Value,
                              MachineInstr::MIFlag Flag) const {
  if (Value == 0 && DstReg == SrcReg)
    return;
  if (isInt<14>(Value)) {
    BuildMI(MBB, MI, DL, get(TRaX::ADDI), DstReg)
        .addReg(SrcReg)
        .addImm(Value)
        .setMIFlag(Flag);
    return;
  }
  MachineRegisterInfo &MRI = MBB.getParent()->getRegInfo();
  Register Scratch = MRI.createVirtualRegister(&TRaX::GPRRegClass);
  materializeConstant(MBB, MI, DL, Scratch, Value, Flag);
  BuildMI(MBB, MI, DL, get(TRaX::ADD), DstReg)
      .addReg(SrcReg)
      .addReg(Scratch, RegState::Kill)
      .setMIFlag(Flag);
}
