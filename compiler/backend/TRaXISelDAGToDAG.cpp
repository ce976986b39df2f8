//===-- TRaXISelDAGToDAG.cpp - TRaX instruction selection -----------------===//

#include "MCTargetDesc/TRaXBaseInfo.h"
#include "TRaX.h"
#include "TRaXISelLowering.h"
#include "TRaXSubtarget.h"
#include "TRaXTargetMachine.h"
#include "llvm/CodeGen/MachineFrameInfo.h"
#include "llvm/CodeGen/SelectionDAGISel.h"
#include "llvm/IR/DiagnosticInfo.h"
#include "llvm/IR/Function.h"

using namespace llvm;

#define DEBUG_TYPE "trax-isel"
#define PASS_NAME "TRaX DAG->DAG Pattern Instruction Selection"

namespace {
class TRaXDAGToDAGISel : public SelectionDAGISel {
  const TRaXSubtarget *Subtarget = nullptr;

public:
  TRaXDAGToDAGISel(TRaXTargetMachine &TM, CodeGenOptLevel OptLevel)
      : SelectionDAGISel(TM, OptLevel) {}

  bool runOnMachineFunction(MachineFunction &MF) override {
    Subtarget = &MF.getSubtarget<TRaXSubtarget>();
    return SelectionDAGISel::runOnMachineFunction(MF);
  }

  void Select(SDNode *N) override;
  /// `m`, `o` and `A` operands: the `imm(reg)` of the local-store loads and
  /// stores.
  bool SelectInlineAsmMemoryOperand(const SDValue &Op,
                                    InlineAsm::ConstraintCode ConstraintID,
                                    std::vector<SDValue> &OutOps) override;

  // Complex patterns (TRaXInstrInfo.td).
  bool selectAddrLocal(SDValue Addr, SDValue &Base, SDValue &Offset);
  bool selectAddrGlobalMem(SDValue Addr, SDValue &Base, SDValue &Offset);
  bool selectAddrGlobalReg(SDValue Addr, SDValue &Reg);
  /// A register shift amount: sll/srl/sra read only its low 5 bits (docs/isa.md),
  /// so a mask or a multiple of 32 added to it can go.
  bool selectShiftAmount(SDValue Amount, SDValue &Reg);

private:
  SDNode *materialize(const SDLoc &DL, MVT VT, int64_t Value);
  SDValue zeroReg(MVT VT) { return CurDAG->getRegister(TRaX::R0, VT); }
  /// The word number that a pointer of address space 1 or 2 (4 x the word) holds.
  SDValue wordOf(SDValue Ptr);
  bool checkMemoryAccess(SDNode *N);

#include "TRaXGenDAGISel.inc"
};

class TRaXDAGToDAGISelLegacy : public SelectionDAGISelLegacy {
public:
  static char ID;
  TRaXDAGToDAGISelLegacy(TRaXTargetMachine &TM, CodeGenOptLevel OptLevel)
      : SelectionDAGISelLegacy(
            ID, std::make_unique<TRaXDAGToDAGISel>(TM, OptLevel)) {}
};
} // namespace

char TRaXDAGToDAGISelLegacy::ID = 0;

SDNode *TRaXDAGToDAGISel::materialize(const SDLoc &DL, MVT VT, int64_t Value) {
  Value = SignExtend64<32>(Value);
  if (isInt<14>(Value))
    return CurDAG->getMachineNode(TRaX::ADDI, DL, VT, zeroReg(VT),
                                  CurDAG->getTargetConstant(Value, DL, MVT::i32));
  uint32_t Lo = TRaXII::lo12(Value);
  SDNode *Hi = CurDAG->getMachineNode(
      TRaX::LUI, DL, Lo ? MVT::i32 : VT,
      CurDAG->getTargetConstant(TRaXII::hi20(Value), DL, MVT::i32));
  if (!Lo)
    return Hi;
  return CurDAG->getMachineNode(TRaX::ADDI, DL, VT, SDValue(Hi, 0),
                                CurDAG->getTargetConstant(Lo, DL, MVT::i32));
}

// Global memory holds only 32-bit words; global registers only take the operations
// TRaX has. Anything else is a clear error, not a selection failure.
bool TRaXDAGToDAGISel::checkMemoryAccess(SDNode *N) {
  auto *Mem = dyn_cast<MemSDNode>(N);
  if (!Mem)
    return true;
  unsigned AS = Mem->getAddressSpace();
  const char *What = nullptr;
  if (AS == TRaXAS::GlobalMemory || AS == TRaXAS::GlobalRegisters) {
    EVT MemVT = Mem->getMemoryVT();
    if (MemVT != MVT::i32 && MemVT != MVT::f32)
      What = AS == TRaXAS::GlobalMemory
                 ? "global memory (address space 1) is accessed in 32-bit words "
                   "only"
                 : "global registers (address space 2) are 32-bit";
    else if (isa<AtomicSDNode>(N) && AS == TRaXAS::GlobalMemory)
      What = "global memory has no atomic operations; use the global "
             "registers (address space 2)";
    else if (AS == TRaXAS::GlobalRegisters && isa<AtomicSDNode>(N)) {
      switch (N->getOpcode()) {
      case ISD::ATOMIC_LOAD:
      case ISD::ATOMIC_STORE:
      case ISD::ATOMIC_LOAD_ADD:
      case ISD::ATOMIC_LOAD_SUB:
      case ISD::ATOMIC_LOAD_UINC_WRAP:
        break;
      default:
        What = "global registers support atomicrmw add, sub and uinc_wrap, and "
               "atomic load and store only";
      }
    }
  } else if (AS != TRaXAS::Local) {
    What = "TRaX has address spaces 0 (local store), 1 (global memory) and 2 "
           "(global registers) only";
  } else if (isa<AtomicSDNode>(N) && N->getOpcode() != ISD::ATOMIC_LOAD &&
             N->getOpcode() != ISD::ATOMIC_STORE) {
    What = "the local store is private to a thread and has no atomic "
           "read-modify-write operations";
  }
  if (!What)
    return true;
  const Function &F = CurDAG->getMachineFunction().getFunction();
  CurDAG->getContext()->diagnose(
      DiagnosticInfoUnsupported(F, What, SDLoc(N).getDebugLoc()));
  return false;
}

void TRaXDAGToDAGISel::Select(SDNode *N) {
  if (N->isMachineOpcode()) {
    N->setNodeId(-1);
    return;
  }
  SDLoc DL(N);
  MVT VT = N->getSimpleValueType(0);

  if (!checkMemoryAccess(N)) {
    // Replace the access by nothing so that selection can finish and report.
    SmallVector<SDValue, 2> Results;
    for (unsigned I = 0, E = N->getNumValues(); I != E; ++I) {
      EVT RVT = N->getValueType(I);
      if (RVT == MVT::Other)
        Results.push_back(N->getOperand(0));
      else
        Results.push_back(SDValue(materialize(DL, RVT.getSimpleVT(), 0), 0));
    }
    CurDAG->ReplaceAllUsesWith(N, Results.data());
    CurDAG->RemoveDeadNode(N);
    return;
  }

  switch (N->getOpcode()) {
  case ISD::Constant: {
    int64_t Imm = cast<ConstantSDNode>(N)->getSExtValue();
    if (Imm == 0) {
      ReplaceNode(N, CurDAG
                         ->getCopyFromReg(CurDAG->getEntryNode(), DL, TRaX::R0, VT)
                         .getNode());
      return;
    }
    ReplaceNode(N, materialize(DL, VT, Imm));
    return;
  }
  case ISD::ConstantFP: {
    APInt Bits = cast<ConstantFPSDNode>(N)->getValueAPF().bitcastToAPInt();
    if (Bits.isZero()) {
      ReplaceNode(N, CurDAG
                         ->getCopyFromReg(CurDAG->getEntryNode(), DL, TRaX::R0, VT)
                         .getNode());
      return;
    }
    ReplaceNode(N, materialize(DL, VT, Bits.getSExtValue()));
    return;
  }
  case ISD::FrameIndex: {
    int FI = cast<FrameIndexSDNode>(N)->getIndex();
    SDValue TFI = CurDAG->getTargetFrameIndex(FI, MVT::i32);
    ReplaceNode(N, CurDAG->getMachineNode(TRaX::ADDI, DL, VT, TFI,
                                          CurDAG->getTargetConstant(0, DL, MVT::i32)));
    return;
  }
  default:
    break;
  }
  SelectCode(N);
}

bool TRaXDAGToDAGISel::selectAddrLocal(SDValue Addr, SDValue &Base,
                                       SDValue &Offset) {
  SDLoc DL(Addr);
  if (auto *FIN = dyn_cast<FrameIndexSDNode>(Addr)) {
    Base = CurDAG->getTargetFrameIndex(FIN->getIndex(), MVT::i32);
    Offset = CurDAG->getTargetConstant(0, DL, MVT::i32);
    return true;
  }
  if (CurDAG->isBaseWithConstantOffset(Addr)) {
    int64_t C = cast<ConstantSDNode>(Addr.getOperand(1))->getSExtValue();
    if (isInt<14>(C)) {
      SDValue B = Addr.getOperand(0);
      if (auto *FIN = dyn_cast<FrameIndexSDNode>(B))
        Base = CurDAG->getTargetFrameIndex(FIN->getIndex(), MVT::i32);
      else
        Base = B;
      Offset = CurDAG->getTargetConstant(C, DL, MVT::i32);
      return true;
    }
  }
  // lw rd, %lo(sym)(hi)
  if (Addr.getOpcode() == ISD::ADD &&
      Addr.getOperand(1).getOpcode() == TRaXISD::LO) {
    Base = Addr.getOperand(0);
    Offset = Addr.getOperand(1).getOperand(0);
    return true;
  }
  // An absolute address below 8 KiB needs no base register.
  if (auto *C = dyn_cast<ConstantSDNode>(Addr)) {
    if (isInt<14>(C->getSExtValue())) {
      Base = zeroReg(MVT::i32);
      Offset = CurDAG->getTargetConstant(C->getSExtValue(), DL, MVT::i32);
      return true;
    }
  }
  Base = Addr;
  Offset = CurDAG->getTargetConstant(0, DL, MVT::i32);
  return true;
}

bool TRaXDAGToDAGISel::SelectInlineAsmMemoryOperand(
    const SDValue &Op, InlineAsm::ConstraintCode ConstraintID,
    std::vector<SDValue> &OutOps) {
  switch (ConstraintID) {
  case InlineAsm::ConstraintCode::m:
  case InlineAsm::ConstraintCode::o:
  case InlineAsm::ConstraintCode::A: {
    SDValue Base, Offset;
    selectAddrLocal(Op, Base, Offset);
    OutOps.push_back(Base);
    OutOps.push_back(Offset);
    return false;
  }
  default:
    return true;
  }
}

SDValue TRaXDAGToDAGISel::wordOf(SDValue Ptr) {
  SDLoc DL(Ptr);
  // (shl w, 2) is how the front end turns a word address into a pointer.
  if (Ptr.getOpcode() == ISD::SHL && isa<ConstantSDNode>(Ptr.getOperand(1)) &&
      Ptr.getConstantOperandVal(1) == 2)
    return Ptr.getOperand(0);
  if (Ptr.getOpcode() == ISD::MUL && isa<ConstantSDNode>(Ptr.getOperand(1)) &&
      Ptr.getConstantOperandVal(1) == 4)
    return Ptr.getOperand(0);
  if (auto *C = dyn_cast<ConstantSDNode>(Ptr)) {
    int64_t W = C->getSExtValue() / 4;
    if (W == 0)
      return zeroReg(MVT::i32);
    return SDValue(materialize(DL, MVT::i32, W), 0);
  }
  // (add (shl a, 2), (shl b, 2)) = 4 * (a + b)
  if (Ptr.getOpcode() == ISD::ADD) {
    SDValue A = Ptr.getOperand(0), B = Ptr.getOperand(1);
    auto IsShl2 = [](SDValue V) {
      return V.getOpcode() == ISD::SHL && isa<ConstantSDNode>(V.getOperand(1)) &&
             V.getConstantOperandVal(1) == 2;
    };
    if (IsShl2(A) && IsShl2(B))
      return SDValue(CurDAG->getMachineNode(TRaX::ADD, DL, MVT::i32,
                                            A.getOperand(0), B.getOperand(0)),
                     0);
  }
  return SDValue(CurDAG->getMachineNode(TRaX::SRLI, DL, MVT::i32, Ptr,
                                        CurDAG->getTargetConstant(2, DL, MVT::i32)),
                 0);
}

bool TRaXDAGToDAGISel::selectAddrGlobalMem(SDValue Addr, SDValue &Base,
                                           SDValue &Offset) {
  SDLoc DL(Addr);
  int64_t Words = 0;
  SDValue Ptr = Addr;
  if (CurDAG->isBaseWithConstantOffset(Addr)) {
    int64_t C = cast<ConstantSDNode>(Addr.getOperand(1))->getSExtValue();
    if (C % 4 == 0 && isInt<14>(C / 4)) {
      Words = C / 4;
      Ptr = Addr.getOperand(0);
    }
  } else if (auto *C = dyn_cast<ConstantSDNode>(Addr)) {
    int64_t W = C->getSExtValue() / 4;
    if (C->getSExtValue() % 4 == 0 && isInt<14>(W)) {
      Base = zeroReg(MVT::i32);
      Offset = CurDAG->getTargetConstant(W, DL, MVT::i32);
      return true;
    }
  }
  Base = wordOf(Ptr);
  Offset = CurDAG->getTargetConstant(Words, DL, MVT::i32);
  return true;
}

bool TRaXDAGToDAGISel::selectAddrGlobalReg(SDValue Addr, SDValue &Reg) {
  Reg = wordOf(Addr);
  return true;
}

bool TRaXDAGToDAGISel::selectShiftAmount(SDValue Amount, SDValue &Reg) {
  // A constant amount is slli/srli/srai's (PatRI).
  if (auto *C = dyn_cast<ConstantSDNode>(Amount))
    if (isUInt<5>(C->getZExtValue()))
      return false;
  Reg = Amount;
  // (and x, m) with m's low 5 bits all set: x.
  if (Amount.getOpcode() == ISD::AND && isa<ConstantSDNode>(Amount.getOperand(1)) &&
      (Amount.getConstantOperandVal(1) & 31) == 31) {
    Reg = Amount.getOperand(0);
    return true;
  }
  // x + 32k: x.
  if (Amount.getOpcode() == ISD::ADD && isa<ConstantSDNode>(Amount.getOperand(1)) &&
      (Amount.getConstantOperandVal(1) & 31) == 0) {
    Reg = Amount.getOperand(0);
    return true;
  }
  if (Amount.getOpcode() == ISD::SUB && isa<ConstantSDNode>(Amount.getOperand(0))) {
    uint64_t C = Amount.getConstantOperandVal(0) & 31;
    SDLoc DL(Amount);
    SDValue X = Amount.getOperand(1);
    // 32k - x: -x.
    if (C == 0) {
      Reg = SDValue(CurDAG->getMachineNode(TRaX::SUB, DL, MVT::i32,
                                           zeroReg(MVT::i32), X),
                    0);
      return true;
    }
    // 32k - 1 - x: ~x.
    if (C == 31) {
      Reg = SDValue(CurDAG->getMachineNode(
                        TRaX::XORI, DL, MVT::i32, X,
                        CurDAG->getTargetConstant(-1, DL, MVT::i32)),
                    0);
      return true;
    }
  }
  return true;
}

FunctionPass *llvm::createTRaXISelDag(TRaXTargetMachine &TM,
                                      CodeGenOptLevel OptLevel) {
  return new TRaXDAGToDAGISelLegacy(TM, OptLevel);
}
