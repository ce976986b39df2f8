//===-- TRaXISelLowering.cpp - TRaX DAG lowering --------------------------===//

#include "TRaXISelLowering.h"
#include "MCTargetDesc/TRaXBaseInfo.h"
#include "TRaX.h"
#include "TRaXMachineFunctionInfo.h"
#include "TRaXSubtarget.h"
#include "TRaXTargetMachine.h"
#include "llvm/ADT/SmallSet.h"
#include "llvm/ADT/StringSwitch.h"
#include "llvm/CodeGen/CallingConvLower.h"
#include "llvm/CodeGen/MachineFrameInfo.h"
#include "llvm/CodeGen/MachineInstrBuilder.h"
#include "llvm/CodeGen/MachineRegisterInfo.h"
#include "llvm/IR/DiagnosticInfo.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/GlobalValue.h"
#include "llvm/Support/ErrorHandling.h"

using namespace llvm;

#define DEBUG_TYPE "trax-lower"

// The first half of a 64-bit argument when only a7 is left: the value goes on the
// stack whole (8-aligned), and a7 stays unused so that the second half, and every later
// argument, follows on the stack in order (docs/isa.md "calling convention").
static bool CC_TRaX_Split64(unsigned ValNo, MVT ValVT, MVT LocVT,
                            CCValAssign::LocInfo LocInfo,
                            ISD::ArgFlagsTy ArgFlags, CCState &State) {
  static const MCPhysReg ArgRegs[] = {TRaX::R4, TRaX::R5, TRaX::R6, TRaX::R7,
                                      TRaX::R8, TRaX::R9, TRaX::R10, TRaX::R11};
  if (State.getFirstUnallocated(ArgRegs) != std::size(ArgRegs) - 1)
    return false; // two registers, or none, are free: the ordinary rules apply
  State.AllocateReg(TRaX::R11);
  unsigned Offset = State.AllocateStack(4, Align(8));
  State.addLoc(CCValAssign::getMem(ValNo, ValVT, Offset, LocVT, LocInfo));
  return true;
}

#include "TRaXGenCallingConv.inc"

TRaXTargetLowering::TRaXTargetLowering(const TargetMachine &TM,
                                       const TRaXSubtarget &STI)
    : TargetLowering(TM), Subtarget(STI) {
  // One register file for integers and floats.
  addRegisterClass(MVT::i32, &TRaX::GPRRegClass);
  addRegisterClass(MVT::f32, &TRaX::GPRRegClass);
  computeRegisterProperties(STI.getRegisterInfo());

  setStackPointerRegisterToSaveRestore(TRaX::R2);
  setBooleanContents(ZeroOrOneBooleanContent);
  setSchedulingPreference(Sched::RegPressure);
  setMinFunctionAlignment(Align(4));
  setPrefFunctionAlignment(Align(4));
  setMaxAtomicSizeInBitsSupported(32);

  for (MVT VT : MVT::integer_valuetypes())
    setLoadExtAction({ISD::EXTLOAD, ISD::SEXTLOAD, ISD::ZEXTLOAD}, VT, MVT::i1,
                     Promote);

  // Control flow: compare-and-branch instructions; no conditional move.
  setOperationAction(ISD::BR_CC, {MVT::i32, MVT::f32}, Expand);
  setOperationAction(ISD::SELECT_CC, {MVT::i32, MVT::f32}, Expand);
  setOperationAction(ISD::SELECT, {MVT::i32, MVT::f32}, Custom);
  setOperationAction(ISD::BR_JT, MVT::Other, Expand);

  // Addresses in the local store: lui %hi + addi %lo.
  setOperationAction({ISD::GlobalAddress, ISD::ExternalSymbol, ISD::BlockAddress,
                      ISD::JumpTable, ISD::ConstantPool},
                     MVT::i32, Custom);
  setOperationAction(ISD::GlobalTLSAddress, MVT::i32, Custom);

  // Variadic arguments are on the stack; va_list is a pointer.
  setOperationAction(ISD::VASTART, MVT::Other, Custom);
  setOperationAction({ISD::VAARG, ISD::VACOPY, ISD::VAEND}, MVT::Other, Expand);
  setOperationAction({ISD::STACKSAVE, ISD::STACKRESTORE}, MVT::Other, Expand);
  setOperationAction(ISD::DYNAMIC_STACKALLOC, MVT::i32, Expand);

  // Integer operations TRaX does not have.
  setOperationAction(ISD::SIGN_EXTEND_INREG, {MVT::i1, MVT::i8, MVT::i16}, Expand);
  setOperationAction({ISD::ROTL, ISD::ROTR, ISD::BSWAP, ISD::CTTZ, ISD::CTLZ,
                      ISD::CTPOP, ISD::SMUL_LOHI, ISD::UMUL_LOHI, ISD::SDIVREM,
                      ISD::UDIVREM, ISD::SHL_PARTS, ISD::SRL_PARTS,
                      ISD::SRA_PARTS, ISD::BITREVERSE},
                     MVT::i32, Expand);
  // Global registers are sequentially consistent and each thread is in order.
  setOperationAction(ISD::ATOMIC_FENCE, MVT::Other, Custom);
  setOperationAction({ISD::TRAP, ISD::DEBUGTRAP}, MVT::Other, Legal);
  setOperationAction({ISD::FRAMEADDR, ISD::RETURNADDR}, MVT::i32, Custom);

  // Floating point: binary32 only; f64 is softened to library calls.
  setOperationAction({ISD::FREM, ISD::FPOW, ISD::FSIN, ISD::FCOS, ISD::FSINCOS,
                      ISD::FEXP, ISD::FEXP2, ISD::FEXP10, ISD::FLOG, ISD::FLOG2,
                      ISD::FLOG10, ISD::FCEIL, ISD::FFLOOR, ISD::FTRUNC,
                      ISD::FRINT, ISD::FNEARBYINT, ISD::FROUND, ISD::FROUNDEVEN,
                      ISD::FMINIMUM, ISD::FMAXIMUM, ISD::FPOWI, ISD::FLDEXP,
                      ISD::FFREXP, ISD::FP16_TO_FP, ISD::FP_TO_FP16,
                      ISD::LROUND, ISD::LLROUND, ISD::LRINT, ISD::LLRINT},
                     MVT::f32, Expand);
  setOperationAction(ISD::FMA, MVT::f32, STI.hasFMA() ? Legal : Expand);
  setOperationAction({ISD::FMINNUM, ISD::FMAXNUM, ISD::FCOPYSIGN}, MVT::f32,
                     Legal);
  setLoadExtAction(ISD::EXTLOAD, MVT::f32, MVT::f16, Expand);
  setTruncStoreAction(MVT::f32, MVT::f16, Expand);
  static const ISD::CondCode FPCCToExpand[] = {
      ISD::SETOGT, ISD::SETOGE, ISD::SETONE, ISD::SETUEQ, ISD::SETUGT,
      ISD::SETUGE, ISD::SETULT, ISD::SETULE, ISD::SETUNE, ISD::SETGT,
      ISD::SETGE,  ISD::SETNE,  ISD::SETO,   ISD::SETUO};
  setCondCodeAction(FPCCToExpand, MVT::f32, Expand);

  // Small memcpy/memset inline; larger ones call the runtime.
  MaxStoresPerMemcpy = MaxStoresPerMemcpyOptSize = 8;
  MaxStoresPerMemmove = MaxStoresPerMemmoveOptSize = 8;
  MaxStoresPerMemset = MaxStoresPerMemsetOptSize = 8;
}

const char *TRaXTargetLowering::getTargetNodeName(unsigned Opcode) const {
  switch (static_cast<TRaXISD::NodeType>(Opcode)) {
#define NODE(N)                                                                \
  case TRaXISD::N:                                                             \
    return "TRaXISD::" #N;
    NODE(CALL)
    NODE(RET)
    NODE(HI)
    NODE(LO)
    NODE(SELECT_CC)
    NODE(THREADID)
    NODE(COREID)
    NODE(L2ID)
    NODE(RSQRT)
    NODE(RCP)
    NODE(RAND)
    NODE(CLOCK)
    NODE(PRINTI)
    NODE(PRINTF)
    NODE(PRINT)
    NODE(BARRIER)
    NODE(SEMACQ)
    NODE(SEMREL)
    NODE(GINCRESET)
    NODE(HALT)
#undef NODE
  case TRaXISD::FIRST_NUMBER:
    break;
  }
  return nullptr;
}

bool TRaXTargetLowering::isFMAFasterThanFMulAndFAdd(const MachineFunction &MF,
                                                    EVT VT) const {
  return Subtarget.hasFMA() && VT.getScalarType() == MVT::f32;
}

// Local store: register + 14-bit byte offset. Global memory: register + 14-bit word
// offset (so a byte offset that is a multiple of 4). No scaled index anywhere.
bool TRaXTargetLowering::isLegalAddressingMode(const DataLayout &DL,
                                               const AddrMode &AM, Type *Ty,
                                               unsigned AS,
                                               Instruction *I) const {
  if (AM.BaseGV)
    return false;
  if (AM.Scale != 0 && !(AM.Scale == 1 && !AM.HasBaseReg))
    return false;
  if (AS == TRaXAS::GlobalMemory)
    return AM.BaseOffs % 4 == 0 && isInt<14>(AM.BaseOffs / 4);
  if (AS == TRaXAS::GlobalRegisters)
    return AM.BaseOffs == 0;
  return isInt<14>(AM.BaseOffs);
}

static void reportUnsupported(SelectionDAG &DAG, const SDLoc &DL,
                              const Twine &Msg) {
  const Function &F = DAG.getMachineFunction().getFunction();
  DAG.getContext()->diagnose(
      DiagnosticInfoUnsupported(F, Msg, DL.getDebugLoc()));
}

SDValue TRaXTargetLowering::LowerOperation(SDValue Op, SelectionDAG &DAG) const {
  switch (Op.getOpcode()) {
  case ISD::GlobalAddress:
  case ISD::ExternalSymbol:
  case ISD::BlockAddress:
  case ISD::JumpTable:
  case ISD::ConstantPool:
    return lowerAddress(Op, DAG);
  case ISD::GlobalTLSAddress:
    reportUnsupported(DAG, SDLoc(Op), "TRaX has no thread-local storage (every "
                                      "global is already per thread)");
    return DAG.getConstant(0, SDLoc(Op), MVT::i32);
  case ISD::SELECT:
    return lowerSELECT(Op, DAG);
  case ISD::VASTART:
    return lowerVASTART(Op, DAG);
  case ISD::ATOMIC_FENCE:
    return Op.getOperand(0);
  case ISD::FRAMEADDR:
  case ISD::RETURNADDR: {
    SDLoc DL(Op);
    if (Op.getConstantOperandVal(0) != 0) {
      reportUnsupported(DAG, DL,
                        "TRaX frames have no back chain: only depth 0 of "
                        "llvm.frameaddress / llvm.returnaddress is supported");
      return DAG.getConstant(0, DL, MVT::i32);
    }
    MachineFunction &MF = DAG.getMachineFunction();
    if (Op.getOpcode() == ISD::FRAMEADDR) {
      MF.getFrameInfo().setFrameAddressIsTaken(true);
      return DAG.getCopyFromReg(DAG.getEntryNode(), DL, TRaX::R3, MVT::i32);
    }
    MF.getFrameInfo().setReturnAddressIsTaken(true);
    Register VReg = MF.addLiveIn(TRaX::R1, &TRaX::GPRRegClass);
    return DAG.getCopyFromReg(DAG.getEntryNode(), DL, VReg, MVT::i32);
  }
  default:
    llvm_unreachable("unexpected operation to lower");
  }
}

void TRaXTargetLowering::ReplaceNodeResults(SDNode *N,
                                            SmallVectorImpl<SDValue> &Results,
                                            SelectionDAG &DAG) const {
  reportUnsupported(DAG, SDLoc(N), "TRaX cannot lower this operation on a " +
                                       N->getValueType(0).getEVTString() +
                                       " value");
}

SDValue TRaXTargetLowering::lowerAddress(SDValue Op, SelectionDAG &DAG) const {
  SDLoc DL(Op);
  EVT VT = Op.getValueType();
  SDValue Hi, Lo;
  if (auto *G = dyn_cast<GlobalAddressSDNode>(Op)) {
    if (G->getAddressSpace() != TRaXAS::Local) {
      reportUnsupported(DAG, DL,
                        "global '" + G->getGlobal()->getName() +
                            "' is in address space " +
                            Twine(G->getAddressSpace()) +
                            "; TRaX program globals live in the local store "
                            "(address space 0)");
      return DAG.getConstant(0, DL, VT);
    }
    Hi = DAG.getTargetGlobalAddress(G->getGlobal(), DL, VT, G->getOffset(),
                                    TRaXII::MO_HI);
    Lo = DAG.getTargetGlobalAddress(G->getGlobal(), DL, VT, G->getOffset(),
                                    TRaXII::MO_LO);
  } else if (auto *S = dyn_cast<ExternalSymbolSDNode>(Op)) {
    Hi = DAG.getTargetExternalSymbol(S->getSymbol(), VT, TRaXII::MO_HI);
    Lo = DAG.getTargetExternalSymbol(S->getSymbol(), VT, TRaXII::MO_LO);
  } else if (auto *B = dyn_cast<BlockAddressSDNode>(Op)) {
    Hi = DAG.getTargetBlockAddress(B->getBlockAddress(), VT, B->getOffset(),
                                   TRaXII::MO_HI);
    Lo = DAG.getTargetBlockAddress(B->getBlockAddress(), VT, B->getOffset(),
                                   TRaXII::MO_LO);
  } else if (auto *J = dyn_cast<JumpTableSDNode>(Op)) {
    Hi = DAG.getTargetJumpTable(J->getIndex(), VT, TRaXII::MO_HI);
    Lo = DAG.getTargetJumpTable(J->getIndex(), VT, TRaXII::MO_LO);
  } else {
    auto *C = cast<ConstantPoolSDNode>(Op);
    Hi = DAG.getTargetConstantPool(C->getConstVal(), VT, C->getAlign(),
                                   C->getOffset(), TRaXII::MO_HI);
    Lo = DAG.getTargetConstantPool(C->getConstVal(), VT, C->getAlign(),
                                   C->getOffset(), TRaXII::MO_LO);
  }
  return DAG.getNode(ISD::ADD, DL, VT, DAG.getNode(TRaXISD::HI, DL, VT, Hi),
                     DAG.getNode(TRaXISD::LO, DL, VT, Lo));
}

/// The branch instruction testing `LHS CC RHS` on integers, swapping the operands
/// for the conditions TRaX only has mirrored (gt, le).
static unsigned branchOpcodeFor(ISD::CondCode CC, SDValue &LHS, SDValue &RHS) {
  switch (CC) {
  case ISD::SETEQ:
    return TRaX::BEQ;
  case ISD::SETNE:
    return TRaX::BNE;
  case ISD::SETLT:
    return TRaX::BLT;
  case ISD::SETGE:
    return TRaX::BGE;
  case ISD::SETULT:
    return TRaX::BLTU;
  case ISD::SETUGE:
    return TRaX::BGEU;
  case ISD::SETGT:
    std::swap(LHS, RHS);
    return TRaX::BLT;
  case ISD::SETLE:
    std::swap(LHS, RHS);
    return TRaX::BGE;
  case ISD::SETUGT:
    std::swap(LHS, RHS);
    return TRaX::BLTU;
  case ISD::SETULE:
    std::swap(LHS, RHS);
    return TRaX::BGEU;
  default:
    return 0;
  }
}

SDValue TRaXTargetLowering::lowerSELECT(SDValue Op, SelectionDAG &DAG) const {
  SDLoc DL(Op);
  SDValue Cond = Op.getOperand(0);
  SDValue TrueV = Op.getOperand(1), FalseV = Op.getOperand(2);
  EVT VT = Op.getValueType();

  // A condition already in a register (0 or 1) choosing between a value and 0 or
  // -1: mask arithmetic, no branch (0 - c is all ones when c is 1). One or two
  // instructions, shared with other selects on the same condition, where the
  // diamond needs a branch and a copy per arm; an integer compare is left to the
  // diamond, whose branch tests it directly.
  if (VT == MVT::i32 && !(Cond.getOpcode() == ISD::SETCC &&
                          Cond.getOperand(0).getValueType() == MVT::i32)) {
    SDValue Zero = DAG.getConstant(0, DL, MVT::i32);
    SDValue AllOnes = DAG.getAllOnesConstant(DL, MVT::i32);
    auto IfSet = [&] { return DAG.getNode(ISD::SUB, DL, VT, Zero, Cond); };
    auto IfClear = [&] { return DAG.getNode(ISD::ADD, DL, VT, Cond, AllOnes); };
    if (isNullConstant(FalseV)) // c ? x : 0
      return DAG.getNode(ISD::AND, DL, VT, IfSet(), TrueV);
    if (isNullConstant(TrueV)) // c ? 0 : y
      return DAG.getNode(ISD::AND, DL, VT, IfClear(), FalseV);
    if (isAllOnesConstant(TrueV)) // c ? -1 : y
      return DAG.getNode(ISD::OR, DL, VT, IfSet(), FalseV);
    if (isAllOnesConstant(FalseV)) // c ? x : -1
      return DAG.getNode(ISD::OR, DL, VT, IfClear(), TrueV);
  }

  // Fold an integer compare into the branch of the diamond.
  if (Cond.getOpcode() == ISD::SETCC &&
      Cond.getOperand(0).getValueType() == MVT::i32) {
    SDValue LHS = Cond.getOperand(0), RHS = Cond.getOperand(1);
    auto CC = cast<CondCodeSDNode>(Cond.getOperand(2))->get();
    if (unsigned Opc = branchOpcodeFor(CC, LHS, RHS))
      return DAG.getNode(TRaXISD::SELECT_CC, DL, VT, LHS, RHS,
                         DAG.getTargetConstant(Opc, DL, MVT::i32), TrueV, FalseV);
  }
  SDValue Zero = DAG.getConstant(0, DL, MVT::i32);
  // An unordered FP compare is the negation of an ordered one TRaX has: branch on
  // the ordered compare being false instead of computing the negation.
  if (Cond.getOpcode() == ISD::SETCC &&
      Cond.getOperand(0).getValueType() == MVT::f32) {
    auto CC = cast<CondCodeSDNode>(Cond.getOperand(2))->get();
    ISD::CondCode Inv = ISD::getSetCCInverse(CC, MVT::f32);
    if (Inv == ISD::SETOLT || Inv == ISD::SETOLE || Inv == ISD::SETOEQ ||
        Inv == ISD::SETOGT || Inv == ISD::SETOGE) {
      SDValue Ordered = DAG.getSetCC(DL, MVT::i32, Cond.getOperand(0),
                                     Cond.getOperand(1), Inv);
      return DAG.getNode(TRaXISD::SELECT_CC, DL, VT, Ordered, Zero,
                         DAG.getTargetConstant(TRaX::BEQ, DL, MVT::i32), TrueV,
                         FalseV);
    }
  }
  // select (xor b, 1) where b is 0 or 1 (a negated FP compare): branch on b == 0.
  if (Cond.getOpcode() == ISD::XOR && isOneConstant(Cond.getOperand(1)) &&
      DAG.MaskedValueIsZero(Cond.getOperand(0), APInt::getHighBitsSet(32, 31)))
    return DAG.getNode(TRaXISD::SELECT_CC, DL, VT, Cond.getOperand(0), Zero,
                       DAG.getTargetConstant(TRaX::BEQ, DL, MVT::i32), TrueV,
                       FalseV);
  return DAG.getNode(TRaXISD::SELECT_CC, DL, VT, Cond, Zero,
                     DAG.getTargetConstant(TRaX::BNE, DL, MVT::i32), TrueV,
                     FalseV);
}

SDValue TRaXTargetLowering::lowerVASTART(SDValue Op, SelectionDAG &DAG) const {
  MachineFunction &MF = DAG.getMachineFunction();
  auto *FuncInfo = MF.getInfo<TRaXMachineFunctionInfo>();
  SDLoc DL(Op);
  SDValue FI = DAG.getFrameIndex(FuncInfo->getVarArgsFrameIndex(),
                                 getPointerTy(MF.getDataLayout()));
  // va_list holds the address of the first variadic argument.
  const Value *SV = cast<SrcValueSDNode>(Op.getOperand(2))->getValue();
  return DAG.getStore(Op.getOperand(0), DL, FI, Op.getOperand(1),
                      MachinePointerInfo(SV));
}

//===----------------------------------------------------------------------===//
// Select pseudo
//===----------------------------------------------------------------------===//

MachineBasicBlock *
TRaXTargetLowering::EmitInstrWithCustomInserter(MachineInstr &MI,
                                                MachineBasicBlock *BB) const {
  assert(MI.getOpcode() == TRaX::Select_GPR && "unexpected custom inserter");
  const TargetInstrInfo &TII = *Subtarget.getInstrInfo();
  DebugLoc DL = MI.getDebugLoc();
  const BasicBlock *LLVMBB = BB->getBasicBlock();
  MachineFunction *F = BB->getParent();
  MachineFunction::iterator It = ++BB->getIterator();

  // Selects that follow on the same condition (a swap, a min/max pair, the two
  // halves of a 64-bit select) share one diamond: one branch and one PHI each. A
  // select that uses the result of an earlier one in the group ends it (its PHI
  // would need the other's incoming values). Instructions between them that do not
  // read the group's results and touch no memory stay before the branch.
  auto SameCondition = [&](const MachineInstr &Other) {
    return Other.getOpcode() == TRaX::Select_GPR &&
           Other.getOperand(1).getReg() == MI.getOperand(1).getReg() &&
           Other.getOperand(2).getReg() == MI.getOperand(2).getReg() &&
           Other.getOperand(3).getImm() == MI.getOperand(3).getImm();
  };
  SmallVector<MachineInstr *, 4> Group = {&MI};
  SmallSet<Register, 4> GroupDefs;
  GroupDefs.insert(MI.getOperand(0).getReg());
  // Debug values between the group's selects move after its PHIs.
  SmallVector<MachineInstr *, 4> DebugBetween;
  MachineBasicBlock::iterator Next = std::next(MachineBasicBlock::iterator(MI));
  auto ReadsGroup = [&](const MachineInstr &Other) {
    return llvm::any_of(Other.uses(), [&](const MachineOperand &MO) {
      return MO.isReg() && GroupDefs.count(MO.getReg());
    });
  };
  // A physical register set before the branch would be live across the diamond
  // (an argument copy before a call that lands after it).
  auto DefinesPhysical = [](const MachineInstr &Other) {
    return llvm::any_of(Other.operands(), [](const MachineOperand &MO) {
      return MO.isReg() && MO.isDef() && MO.getReg().isPhysical();
    });
  };
  for (MachineBasicBlock::iterator Scan = Next; Scan != BB->end(); ++Scan) {
    if (Scan->isDebugInstr())
      continue;
    if (!SameCondition(*Scan)) {
      if (Scan->mayLoadOrStore() || Scan->hasUnmodeledSideEffects() ||
          Scan->isCall() || Scan->isTerminator() || Scan->usesCustomInsertionHook() ||
          Scan->isPHI() || ReadsGroup(*Scan) || DefinesPhysical(*Scan))
        break;
      continue; // computed before the branch, as before
    }
    if (GroupDefs.count(Scan->getOperand(4).getReg()) ||
        GroupDefs.count(Scan->getOperand(5).getReg()))
      break;
    for (MachineBasicBlock::iterator D = Next; D != Scan; ++D)
      if (D->isDebugInstr())
        DebugBetween.push_back(&*D);
    Group.push_back(&*Scan);
    GroupDefs.insert(Scan->getOperand(0).getReg());
    Next = std::next(Scan);
  }

  //   HeadMBB: b<cc> lhs, rhs, TailMBB
  //   FalseMBB: (falls through)
  //   TailMBB: dst = phi [true, HeadMBB], [false, FalseMBB] for each select
  MachineBasicBlock *HeadMBB = BB;
  MachineBasicBlock *FalseMBB = F->CreateMachineBasicBlock(LLVMBB);
  MachineBasicBlock *TailMBB = F->CreateMachineBasicBlock(LLVMBB);
  F->insert(It, FalseMBB);
  F->insert(It, TailMBB);

  TailMBB->splice(TailMBB->begin(), HeadMBB, Next, HeadMBB->end());
  TailMBB->transferSuccessorsAndUpdatePHIs(HeadMBB);
  HeadMBB->addSuccessor(FalseMBB);
  HeadMBB->addSuccessor(TailMBB);
  FalseMBB->addSuccessor(TailMBB);

  BuildMI(HeadMBB, DL, TII.get(MI.getOperand(3).getImm()))
      .addReg(MI.getOperand(1).getReg())
      .addReg(MI.getOperand(2).getReg())
      .addMBB(TailMBB);

  MachineBasicBlock::iterator InsertPt = TailMBB->begin();
  for (MachineInstr *Select : Group) {
    BuildMI(*TailMBB, InsertPt, Select->getDebugLoc(), TII.get(TRaX::PHI),
            Select->getOperand(0).getReg())
        .addReg(Select->getOperand(4).getReg())
        .addMBB(HeadMBB)
        .addReg(Select->getOperand(5).getReg())
        .addMBB(FalseMBB);
    Select->eraseFromParent();
  }
  for (MachineInstr *D : DebugBetween)
    TailMBB->splice(InsertPt, HeadMBB, D->getIterator());
  return TailMBB;
}

//===----------------------------------------------------------------------===//
// Calling convention
//===----------------------------------------------------------------------===//

// Promoted small integers come back to their own type.
static SDValue convertLocToVal(SelectionDAG &DAG, SDValue Val,
                               const CCValAssign &VA, const SDLoc &DL) {
  switch (VA.getLocInfo()) {
  case CCValAssign::Full:
    break;
  case CCValAssign::SExt:
    Val = DAG.getNode(ISD::AssertSext, DL, VA.getLocVT(), Val,
                      DAG.getValueType(VA.getValVT()));
    Val = DAG.getNode(ISD::TRUNCATE, DL, VA.getValVT(), Val);
    break;
  case CCValAssign::ZExt:
    Val = DAG.getNode(ISD::AssertZext, DL, VA.getLocVT(), Val,
                      DAG.getValueType(VA.getValVT()));
    Val = DAG.getNode(ISD::TRUNCATE, DL, VA.getValVT(), Val);
    break;
  case CCValAssign::AExt:
    Val = DAG.getNode(ISD::TRUNCATE, DL, VA.getValVT(), Val);
    break;
  case CCValAssign::BCvt:
    Val = DAG.getNode(ISD::BITCAST, DL, VA.getValVT(), Val);
    break;
  default:
    llvm_unreachable("unexpected argument location");
  }
  return Val;
}

static SDValue convertValToLoc(SelectionDAG &DAG, SDValue Val,
                               const CCValAssign &VA, const SDLoc &DL) {
  switch (VA.getLocInfo()) {
  case CCValAssign::Full:
    return Val;
  case CCValAssign::SExt:
    return DAG.getNode(ISD::SIGN_EXTEND, DL, VA.getLocVT(), Val);
  case CCValAssign::ZExt:
    return DAG.getNode(ISD::ZERO_EXTEND, DL, VA.getLocVT(), Val);
  case CCValAssign::AExt:
    return DAG.getNode(ISD::ANY_EXTEND, DL, VA.getLocVT(), Val);
  case CCValAssign::BCvt:
    return DAG.getNode(ISD::BITCAST, DL, VA.getLocVT(), Val);
  default:
    llvm_unreachable("unexpected argument location");
  }
}

SDValue TRaXTargetLowering::LowerFormalArguments(
    SDValue Chain, CallingConv::ID CallConv, bool IsVarArg,
    const SmallVectorImpl<ISD::InputArg> &Ins, const SDLoc &DL,
    SelectionDAG &DAG, SmallVectorImpl<SDValue> &InVals) const {
  MachineFunction &MF = DAG.getMachineFunction();
  MachineFrameInfo &MFI = MF.getFrameInfo();
  MachineRegisterInfo &RegInfo = MF.getRegInfo();

  SmallVector<CCValAssign, 16> ArgLocs;
  CCState CCInfo(CallConv, IsVarArg, MF, ArgLocs, *DAG.getContext());
  CCInfo.AnalyzeFormalArguments(Ins, CC_TRaX);

  for (unsigned I = 0, E = ArgLocs.size(); I != E; ++I) {
    CCValAssign &VA = ArgLocs[I];
    if (Ins[I].Flags.isByVal()) {
      reportUnsupported(DAG, DL, "TRaX passes aggregates indirectly, not byval");
      InVals.push_back(DAG.getUNDEF(VA.getValVT()));
      continue;
    }
    SDValue Val;
    if (VA.isRegLoc()) {
      Register VReg = RegInfo.createVirtualRegister(&TRaX::GPRRegClass);
      RegInfo.addLiveIn(VA.getLocReg(), VReg);
      Val = DAG.getCopyFromReg(Chain, DL, VReg, VA.getLocVT());
    } else {
      assert(VA.isMemLoc() && "argument neither in a register nor in memory");
      int FI = MFI.CreateFixedObject(VA.getLocVT().getStoreSize(),
                                     VA.getLocMemOffset(), /*IsImmutable=*/true);
      SDValue FIN = DAG.getFrameIndex(FI, MVT::i32);
      Val = DAG.getLoad(VA.getLocVT(), DL, Chain, FIN,
                        MachinePointerInfo::getFixedStack(MF, FI));
    }
    InVals.push_back(convertLocToVal(DAG, Val, VA, DL));
  }

  if (IsVarArg) {
    // The variadic arguments start right after the named stack arguments.
    auto *FuncInfo = MF.getInfo<TRaXMachineFunctionInfo>();
    FuncInfo->setVarArgsFrameIndex(
        MFI.CreateFixedObject(4, CCInfo.getStackSize(), /*IsImmutable=*/true));
  }
  return Chain;
}

bool TRaXTargetLowering::CanLowerReturn(
    CallingConv::ID CallConv, MachineFunction &MF, bool IsVarArg,
    const SmallVectorImpl<ISD::OutputArg> &Outs, LLVMContext &Context) const {
  SmallVector<CCValAssign, 4> RVLocs;
  CCState CCInfo(CallConv, IsVarArg, MF, RVLocs, Context);
  return CCInfo.CheckReturn(Outs, RetCC_TRaX);
}

SDValue
TRaXTargetLowering::LowerReturn(SDValue Chain, CallingConv::ID CallConv,
                                bool IsVarArg,
                                const SmallVectorImpl<ISD::OutputArg> &Outs,
                                const SmallVectorImpl<SDValue> &OutVals,
                                const SDLoc &DL, SelectionDAG &DAG) const {
  MachineFunction &MF = DAG.getMachineFunction();
  SmallVector<CCValAssign, 4> RVLocs;
  CCState CCInfo(CallConv, IsVarArg, MF, RVLocs, *DAG.getContext());
  CCInfo.AnalyzeReturn(Outs, RetCC_TRaX);

  SDValue Glue;
  SmallVector<SDValue, 4> RetOps(1, Chain);
  for (unsigned I = 0, E = RVLocs.size(); I != E; ++I) {
    CCValAssign &VA = RVLocs[I];
    assert(VA.isRegLoc() && "return value must be in a register");
    SDValue Val = convertValToLoc(DAG, OutVals[I], VA, DL);
    Chain = DAG.getCopyToReg(Chain, DL, VA.getLocReg(), Val, Glue);
    Glue = Chain.getValue(1);
    RetOps.push_back(DAG.getRegister(VA.getLocReg(), VA.getLocVT()));
  }
  RetOps[0] = Chain;
  if (Glue.getNode())
    RetOps.push_back(Glue);
  return DAG.getNode(TRaXISD::RET, DL, MVT::Other, RetOps);
}

SDValue TRaXTargetLowering::lowerCallResult(
    SDValue Chain, SDValue InGlue, CallingConv::ID CallConv, bool IsVarArg,
    const SmallVectorImpl<ISD::InputArg> &Ins, const SDLoc &DL,
    SelectionDAG &DAG, SmallVectorImpl<SDValue> &InVals) const {
  SmallVector<CCValAssign, 4> RVLocs;
  CCState CCInfo(CallConv, IsVarArg, DAG.getMachineFunction(), RVLocs,
                 *DAG.getContext());
  CCInfo.AnalyzeCallResult(Ins, RetCC_TRaX);
  for (CCValAssign &VA : RVLocs) {
    SDValue Val =
        DAG.getCopyFromReg(Chain, DL, VA.getLocReg(), VA.getLocVT(), InGlue);
    Chain = Val.getValue(1);
    InGlue = Val.getValue(2);
    InVals.push_back(convertLocToVal(DAG, Val, VA, DL));
  }
  return Chain;
}

SDValue TRaXTargetLowering::LowerCall(CallLoweringInfo &CLI,
                                      SmallVectorImpl<SDValue> &InVals) const {
  if (SDValue Builtin = lowerTRaXBuiltinCall(CLI, InVals))
    return Builtin;

  SelectionDAG &DAG = CLI.DAG;
  SDLoc &DL = CLI.DL;
  SmallVectorImpl<ISD::OutputArg> &Outs = CLI.Outs;
  SmallVectorImpl<SDValue> &OutVals = CLI.OutVals;
  SDValue Chain = CLI.Chain;
  SDValue Callee = CLI.Callee;
  MachineFunction &MF = DAG.getMachineFunction();
  CLI.IsTailCall = false;

  // Named i32 arguments in a0..a7 and f32 ones in t0..t7, then the stack;
  // variadic ones always on the stack.
  SmallVector<CCValAssign, 16> ArgLocs;
  CCState CCInfo(CLI.CallConv, CLI.IsVarArg, MF, ArgLocs, *DAG.getContext());
  for (unsigned I = 0, E = Outs.size(); I != E; ++I) {
    MVT VT = Outs[I].VT;
    ISD::ArgFlagsTy Flags = Outs[I].Flags;
    CCAssignFn *Fn = Outs[I].IsFixed ? CC_TRaX : CC_TRaX_VarArg;
    if (Fn(I, VT, VT, CCValAssign::Full, Flags, CCInfo))
      report_fatal_error(Twine("TRaX: cannot pass an argument of type ") +
                         EVT(VT).getEVTString());
  }
  unsigned NumBytes = alignTo(CCInfo.getStackSize(), Align(16));

  Chain = DAG.getCALLSEQ_START(Chain, NumBytes, 0, DL);

  SmallVector<std::pair<unsigned, SDValue>, 8> RegsToPass;
  SmallVector<SDValue, 8> MemOpChains;
  SDValue StackPtr;
  for (unsigned I = 0, E = ArgLocs.size(); I != E; ++I) {
    CCValAssign &VA = ArgLocs[I];
    if (Outs[I].Flags.isByVal())
      reportUnsupported(DAG, DL, "TRaX passes aggregates indirectly, not byval");
    SDValue Arg = convertValToLoc(DAG, OutVals[I], VA, DL);
    if (VA.isRegLoc()) {
      RegsToPass.push_back({VA.getLocReg(), Arg});
      continue;
    }
    if (!StackPtr.getNode())
      StackPtr = DAG.getCopyFromReg(Chain, DL, TRaX::R2, MVT::i32);
    SDValue Addr = DAG.getNode(ISD::ADD, DL, MVT::i32, StackPtr,
                               DAG.getIntPtrConstant(VA.getLocMemOffset(), DL));
    MemOpChains.push_back(DAG.getStore(Chain, DL, Arg, Addr, MachinePointerInfo()));
  }
  if (!MemOpChains.empty())
    Chain = DAG.getNode(ISD::TokenFactor, DL, MVT::Other, MemOpChains);

  SDValue Glue;
  for (auto &Reg : RegsToPass) {
    Chain = DAG.getCopyToReg(Chain, DL, Reg.first, Reg.second, Glue);
    Glue = Chain.getValue(1);
  }

  if (auto *G = dyn_cast<GlobalAddressSDNode>(Callee))
    Callee = DAG.getTargetGlobalAddress(G->getGlobal(), DL, MVT::i32,
                                        G->getOffset());
  else if (auto *S = dyn_cast<ExternalSymbolSDNode>(Callee))
    Callee = DAG.getTargetExternalSymbol(S->getSymbol(), MVT::i32);

  SmallVector<SDValue, 8> Ops = {Chain, Callee};
  for (auto &Reg : RegsToPass)
    Ops.push_back(DAG.getRegister(Reg.first, Reg.second.getValueType()));
  const TargetRegisterInfo *TRI = Subtarget.getRegisterInfo();
  Ops.push_back(DAG.getRegisterMask(TRI->getCallPreservedMask(MF, CLI.CallConv)));
  if (Glue.getNode())
    Ops.push_back(Glue);

  SDVTList NodeTys = DAG.getVTList(MVT::Other, MVT::Glue);
  Chain = DAG.getNode(TRaXISD::CALL, DL, NodeTys, Ops);
  Glue = Chain.getValue(1);

  Chain = DAG.getCALLSEQ_END(Chain, NumBytes, 0, Glue, DL);
  Glue = Chain.getValue(1);

  return lowerCallResult(Chain, Glue, CLI.CallConv, CLI.IsVarArg, CLI.Ins, DL,
                         DAG, InVals);
}

//===----------------------------------------------------------------------===//
// Reserved __trax_* functions (docs/backend.md)
//===----------------------------------------------------------------------===//

SDValue
TRaXTargetLowering::lowerTRaXBuiltinCall(CallLoweringInfo &CLI,
                                         SmallVectorImpl<SDValue> &InVals) const {
  StringRef Name;
  if (auto *G = dyn_cast<GlobalAddressSDNode>(CLI.Callee))
    Name = G->getGlobal()->getName();
  else if (auto *S = dyn_cast<ExternalSymbolSDNode>(CLI.Callee))
    Name = S->getSymbol();
  if (!Name.starts_with("__trax_"))
    return SDValue();

  enum Kind { Pure, Chained };
  struct Builtin {
    unsigned Opcode;
    unsigned NumArgs;
    bool HasResult;
    Kind K;
  };
  std::optional<Builtin> B =
      StringSwitch<std::optional<Builtin>>(Name)
          .Case("__trax_threadid", Builtin{TRaXISD::THREADID, 0, true, Pure})
          .Case("__trax_coreid", Builtin{TRaXISD::COREID, 0, true, Pure})
          .Case("__trax_l2id", Builtin{TRaXISD::L2ID, 0, true, Pure})
          .Case("__trax_rsqrt", Builtin{TRaXISD::RSQRT, 1, true, Pure})
          .Case("__trax_rcp", Builtin{TRaXISD::RCP, 1, true, Pure})
          .Case("__trax_rand", Builtin{TRaXISD::RAND, 0, true, Chained})
          .Case("__trax_clock", Builtin{TRaXISD::CLOCK, 0, true, Chained})
          .Case("__trax_printi", Builtin{TRaXISD::PRINTI, 1, false, Chained})
          .Case("__trax_printf", Builtin{TRaXISD::PRINTF, 1, false, Chained})
          .Case("__trax_print", Builtin{TRaXISD::PRINT, 2, false, Chained})
          .Case("__trax_barrier", Builtin{TRaXISD::BARRIER, 0, false, Chained})
          .Case("__trax_semacq", Builtin{TRaXISD::SEMACQ, 1, false, Chained})
          .Case("__trax_semrel", Builtin{TRaXISD::SEMREL, 1, false, Chained})
          .Case("__trax_gincreset",
                Builtin{TRaXISD::GINCRESET, 2, true, Chained})
          .Case("__trax_halt", Builtin{TRaXISD::HALT, 0, false, Chained})
          .Default(std::nullopt);

  SelectionDAG &DAG = CLI.DAG;
  const SDLoc &DL = CLI.DL;
  CLI.IsTailCall = false;
  if (!B || CLI.OutVals.size() != B->NumArgs ||
      CLI.Ins.size() != (B->HasResult ? 1u : 0u)) {
    reportUnsupported(DAG, DL,
                      "'" + Name +
                          "' is reserved for TRaX operations and this is not one "
                          "of them, or its signature is wrong (see docs/backend.md)");
    for (const ISD::InputArg &In : CLI.Ins)
      InVals.push_back(DAG.getUNDEF(In.VT));
    return CLI.Chain;
  }

  SmallVector<SDValue, 3> Ops;
  if (B->K == Chained)
    Ops.push_back(CLI.Chain);
  for (SDValue Arg : CLI.OutVals) {
    // The operation takes the 32-bit word as is (an i32 or an f32 pattern).
    EVT VT = Arg.getValueType();
    bool WantFloat = B->Opcode == TRaXISD::PRINTF || B->Opcode == TRaXISD::RSQRT ||
                     B->Opcode == TRaXISD::RCP;
    if (WantFloat && VT == MVT::i32)
      Arg = DAG.getNode(ISD::BITCAST, DL, MVT::f32, Arg);
    else if (!WantFloat && VT == MVT::f32)
      Arg = DAG.getNode(ISD::BITCAST, DL, MVT::i32, Arg);
    Ops.push_back(Arg);
  }

  SmallVector<EVT, 2> VTs;
  if (B->HasResult)
    VTs.push_back(CLI.Ins[0].VT == MVT::f32 || B->Opcode == TRaXISD::RAND ||
                          B->Opcode == TRaXISD::RSQRT || B->Opcode == TRaXISD::RCP
                      ? MVT::f32
                      : MVT::i32);
  if (B->K == Chained)
    VTs.push_back(MVT::Other);
  SDValue Node = DAG.getNode(B->Opcode, DL, DAG.getVTList(VTs), Ops);

  if (B->HasResult) {
    SDValue Result = Node.getValue(0);
    if (Result.getValueType() != CLI.Ins[0].VT)
      Result = DAG.getNode(ISD::BITCAST, DL, CLI.Ins[0].VT, Result);
    InVals.push_back(Result);
  }
  return B->K == Chained ? Node.getValue(B->HasResult ? 1 : 0) : CLI.Chain;
}
