//===-- TRaXISelLowering.h - TRaX DAG lowering ------------------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAXISELLOWERING_H
#define LLVM_LIB_TARGET_TRAX_TRAXISELLOWERING_H

#include "llvm/CodeGen/SelectionDAG.h"
#include "llvm/CodeGen/TargetLowering.h"

namespace llvm {
class TRaXSubtarget;
class TRaXTargetMachine;

namespace TRaXISD {
enum NodeType : unsigned {
  FIRST_NUMBER = ISD::BUILTIN_OP_END,
  CALL,      // jal ra, callee / jalr ra, reg
  RET,       // jalr zero, ra, 0
  HI,        // lui %hi(sym)
  LO,        // the %lo(sym) addend
  SELECT_CC, // (lhs, rhs, branch opcode, true value, false value)
  // TRaX operations, from calls to the reserved __trax_* functions.
  THREADID,
  COREID,
  L2ID,
  RSQRT,
  RCP,
  RAND,
  CLOCK,
  PRINTI,
  PRINTF,
  PRINT,
  BARRIER,
  SEMACQ,
  SEMREL,
  GINCRESET,
  HALT,
};
} // namespace TRaXISD

class TRaXTargetLowering : public TargetLowering {
  const TRaXSubtarget &Subtarget;

public:
  TRaXTargetLowering(const TargetMachine &TM, const TRaXSubtarget &STI);

  const char *getTargetNodeName(unsigned Opcode) const override;
  SDValue LowerOperation(SDValue Op, SelectionDAG &DAG) const override;
  void ReplaceNodeResults(SDNode *N, SmallVectorImpl<SDValue> &Results,
                          SelectionDAG &DAG) const override;

  EVT getSetCCResultType(const DataLayout &DL, LLVMContext &Context,
                         EVT VT) const override {
    return MVT::i32;
  }
  bool isFMAFasterThanFMulAndFAdd(const MachineFunction &MF,
                                  EVT VT) const override;
  bool isFPImmLegal(const APFloat &Imm, EVT VT,
                    bool ForCodeSize) const override {
    return VT == MVT::f32; // lui/addi on the shared register file
  }
  bool isLegalICmpImmediate(int64_t Imm) const override { return isInt<14>(Imm); }
  bool isLegalAddImmediate(int64_t Imm) const override { return isInt<14>(Imm); }
  bool isLegalAddressingMode(const DataLayout &DL, const AddrMode &AM, Type *Ty,
                             unsigned AS,
                             Instruction *I = nullptr) const override;
  // Static code, no PIC: %hi/%lo(sym + offset) is always fine.
  bool isOffsetFoldingLegal(const GlobalAddressSDNode *GA) const override {
    return true;
  }
  bool shouldConvertConstantLoadToIntImm(const APInt &Imm,
                                         Type *Ty) const override {
    return true;
  }
  // Compare results are 0/1 in registers: or/and-ing them is one instruction, and
  // a select sequence would be one branch diamond per condition.
  bool shouldNormalizeToSelectSequence(LLVMContext &, EVT) const override {
    return false;
  }
  bool isCheapToSpeculateCttz(Type *Ty) const override { return false; }
  bool isCheapToSpeculateCtlz(Type *Ty) const override { return false; }

  // Inline assembly (TRaXInlineAsmConstraints.cpp; docs/backend.md "Inline
  // assembly").
  ConstraintType getConstraintType(StringRef Constraint) const override;
  std::pair<unsigned, const TargetRegisterClass *>
  getRegForInlineAsmConstraint(const TargetRegisterInfo *TRI,
                               StringRef Constraint, MVT VT) const override;
  InlineAsm::ConstraintCode
  getInlineAsmMemConstraint(StringRef ConstraintCode) const override;
  void LowerAsmOperandForConstraint(SDValue Op, StringRef Constraint,
                                    std::vector<SDValue> &Ops,
                                    SelectionDAG &DAG) const override;
  /// The value range an immediate constraint letter (I, J, K) accepts, if it is
  /// one: the limits of the instruction fields it stands for.
  static std::optional<std::pair<int64_t, int64_t>>
  immediateConstraintRange(StringRef Constraint);
  /// The register a `{name}` constraint names: a TRaX name (r5, a1, t8, ...) or
  /// the RISC-V name the riscv32 front end writes (x10 is RISC-V's a0, so TRaX's
  /// a0); 0 if there is none. `Why` then says why.
  static unsigned namedRegister(const TargetRegisterInfo *TRI, StringRef Name,
                                std::string *Why = nullptr);

  MachineBasicBlock *
  EmitInstrWithCustomInserter(MachineInstr &MI,
                              MachineBasicBlock *BB) const override;

  SDValue LowerFormalArguments(SDValue Chain, CallingConv::ID CallConv,
                               bool IsVarArg,
                               const SmallVectorImpl<ISD::InputArg> &Ins,
                               const SDLoc &DL, SelectionDAG &DAG,
                               SmallVectorImpl<SDValue> &InVals) const override;
  SDValue LowerCall(CallLoweringInfo &CLI,
                    SmallVectorImpl<SDValue> &InVals) const override;
  bool CanLowerReturn(CallingConv::ID CallConv, MachineFunction &MF,
                      bool IsVarArg,
                      const SmallVectorImpl<ISD::OutputArg> &Outs,
                      LLVMContext &Context) const override;
  SDValue LowerReturn(SDValue Chain, CallingConv::ID CallConv, bool IsVarArg,
                      const SmallVectorImpl<ISD::OutputArg> &Outs,
                      const SmallVectorImpl<SDValue> &OutVals, const SDLoc &DL,
                      SelectionDAG &DAG) const override;

private:
  SDValue lowerAddress(SDValue Op, SelectionDAG &DAG) const;
  SDValue lowerSELECT(SDValue Op, SelectionDAG &DAG) const;
  SDValue lowerVASTART(SDValue Op, SelectionDAG &DAG) const;
  /// Lowers a call to a reserved __trax_* function to its instruction; returns an
  /// empty SDValue when the callee is not one of them.
  SDValue lowerTRaXBuiltinCall(CallLoweringInfo &CLI,
                               SmallVectorImpl<SDValue> &InVals) const;
  SDValue lowerCallResult(SDValue Chain, SDValue InGlue,
                          CallingConv::ID CallConv, bool IsVarArg,
                          const SmallVectorImpl<ISD::InputArg> &Ins,
                          const SDLoc &DL, SelectionDAG &DAG,
                          SmallVectorImpl<SDValue> &InVals) const;
};

} // namespace llvm

#endif
