//===-- TRaXInstrInfo.td - TRaX instructions and patterns --*- tablegen -*-===//
//
// Operands, the instruction definitions generated from docs/isa.csv, code-generation
// pseudos and every selection pattern.
//
//===----------------------------------------------------------------------===//

//===----------------------------------------------------------------------===//
// Target-specific DAG nodes
//===----------------------------------------------------------------------===//

def SDT_TRaXCall : SDTypeProfile<0, -1, [SDTCisVT<0, i32>]>;
def SDT_TRaXCallSeqStart : SDCallSeqStart<[SDTCisVT<0, i32>, SDTCisVT<1, i32>]>;
def SDT_TRaXCallSeqEnd : SDCallSeqEnd<[SDTCisVT<0, i32>, SDTCisVT<1, i32>]>;
// (lhs, rhs, TRaX condition code, value if true, value if false)
def SDT_TRaXSelectCC : SDTypeProfile<1, 5, [SDTCisVT<1, i32>, SDTCisVT<2, i32>,
                                            SDTCisVT<3, i32>, SDTCisSameAs<0, 4>,
                                            SDTCisSameAs<4, 5>]>;

def TRaXcall : SDNode<"TRaXISD::CALL", SDT_TRaXCall,
                      [SDNPHasChain, SDNPOptInGlue, SDNPOutGlue, SDNPVariadic]>;
def TRaXret : SDNode<"TRaXISD::RET", SDTNone,
                     [SDNPHasChain, SDNPOptInGlue, SDNPVariadic]>;
def callseq_start : SDNode<"ISD::CALLSEQ_START", SDT_TRaXCallSeqStart,
                           [SDNPHasChain, SDNPOutGlue]>;
def callseq_end : SDNode<"ISD::CALLSEQ_END", SDT_TRaXCallSeqEnd,
                         [SDNPHasChain, SDNPOptInGlue, SDNPOutGlue]>;
def TRaXhi : SDNode<"TRaXISD::HI", SDTIntUnaryOp>;
def TRaXlo : SDNode<"TRaXISD::LO", SDTIntUnaryOp>;
def TRaXselectcc : SDNode<"TRaXISD::SELECT_CC", SDT_TRaXSelectCC>;

// TRaX operations reached through the reserved __trax_* functions (docs/backend.md).
def SDT_I32 : SDTypeProfile<1, 0, [SDTCisVT<0, i32>]>;
def SDT_F32 : SDTypeProfile<1, 0, [SDTCisVT<0, f32>]>;
def SDT_UnaryI32 : SDTypeProfile<0, 1, [SDTCisVT<0, i32>]>;
def SDT_UnaryF32 : SDTypeProfile<0, 1, [SDTCisVT<0, f32>]>;
def SDT_Print : SDTypeProfile<0, 2, [SDTCisVT<0, i32>, SDTCisVT<1, i32>]>;
def SDT_FUnary : SDTypeProfile<1, 1, [SDTCisVT<0, f32>, SDTCisVT<1, f32>]>;

// Pure: no chain, so the DAG combiner can CSE them and MachineLICM can hoist them.
def TRaXthreadid : SDNode<"TRaXISD::THREADID", SDT_I32>;
def TRaXcoreid : SDNode<"TRaXISD::COREID", SDT_I32>;
def TRaXl2id : SDNode<"TRaXISD::L2ID", SDT_I32>;
def TRaXrsqrt : SDNode<"TRaXISD::RSQRT", SDT_FUnary>;
def TRaXrcp : SDNode<"TRaXISD::RCP", SDT_FUnary>;
// Hidden state or output: chained and never merged.
def TRaXrand : SDNode<"TRaXISD::RAND", SDT_F32, [SDNPHasChain, SDNPSideEffect]>;
def TRaXclock : SDNode<"TRaXISD::CLOCK", SDT_I32, [SDNPHasChain, SDNPSideEffect]>;
def TRaXprinti : SDNode<"TRaXISD::PRINTI", SDT_UnaryI32, [SDNPHasChain, SDNPSideEffect]>;
def TRaXprintf : SDNode<"TRaXISD::PRINTF", SDT_UnaryF32, [SDNPHasChain, SDNPSideEffect]>;
def TRaXprint : SDNode<"TRaXISD::PRINT", SDT_Print,
                       [SDNPHasChain, SDNPSideEffect, SDNPMayLoad]>;
// Synchronisation orders every memory access around it.
def TRaXbarrier : SDNode<"TRaXISD::BARRIER", SDTNone,
                         [SDNPHasChain, SDNPSideEffect, SDNPMayLoad, SDNPMayStore]>;
def TRaXsemacq : SDNode<"TRaXISD::SEMACQ", SDT_UnaryI32,
                        [SDNPHasChain, SDNPSideEffect, SDNPMayLoad, SDNPMayStore]>;
def TRaXsemrel : SDNode<"TRaXISD::SEMREL", SDT_UnaryI32,
                        [SDNPHasChain, SDNPSideEffect, SDNPMayLoad, SDNPMayStore]>;
def TRaXgincreset : SDNode<"TRaXISD::GINCRESET",
                            SDTypeProfile<1, 2, [SDTCisVT<0, i32>, SDTCisVT<1, i32>,
                                                 SDTCisVT<2, i32>]>,
                            [SDNPHasChain, SDNPSideEffect, SDNPMayLoad, SDNPMayStore]>;
def TRaXhalt : SDNode<"TRaXISD::HALT", SDTNone, [SDNPHasChain, SDNPSideEffect]>;

//===----------------------------------------------------------------------===//
// Operands
//===----------------------------------------------------------------------===//

// Assembler operand classes: the asm parser (AsmParser/) implements is<Name>().
class TRaXImmAsmOperand<string name> : AsmOperandClass {
  let Name = name;
  let RenderMethod = "addImmOperands";
  let DiagnosticType = "Invalid" # name;
}
def SImm14AsmOperand : TRaXImmAsmOperand<"SImm14">;
def UImm5AsmOperand : TRaXImmAsmOperand<"UImm5">;
def UImm20AsmOperand : TRaXImmAsmOperand<"UImm20">;
def BrTargetAsmOperand : TRaXImmAsmOperand<"BrTarget">;
def JalTargetAsmOperand : TRaXImmAsmOperand<"JalTarget">;

// 14-bit signed immediate; also %lo(sym) (always in 0..4095).
def simm14 : Operand<i32>, ImmLeaf<i32, [{ return isInt<14>(Imm); }]> {
  let ParserMatchClass = SImm14AsmOperand;
  let EncoderMethod = "getImmOpValue";
  let DecoderMethod = "decodeSImmOperand<14>";
  let OperandType = "OPERAND_IMMEDIATE";
}
def uimm5 : Operand<i32>, ImmLeaf<i32, [{ return isUInt<5>(Imm); }]> {
  let ParserMatchClass = UImm5AsmOperand;
  let EncoderMethod = "getImmOpValue";
  let DecoderMethod = "decodeUImmOperand<5>";
  let OperandType = "OPERAND_IMMEDIATE";
}
// 20-bit upper immediate of lui; also %hi(sym).
def uimm20 : Operand<i32>, ImmLeaf<i32, [{ return isUInt<20>(Imm); }]> {
  let ParserMatchClass = UImm20AsmOperand;
  let EncoderMethod = "getImmOpValue";
  let DecoderMethod = "decodeUImmOperand<20>";
  let OperandType = "OPERAND_IMMEDIATE";
}
// Branch and jump targets count words from the branch itself.
def brtarget : Operand<OtherVT> {
  let ParserMatchClass = BrTargetAsmOperand;
  let EncoderMethod = "getBranchTargetOpValue";
  let DecoderMethod = "decodeBranchTarget<14>";
  let PrintMethod = "printBranchOperand";
  let OperandType = "OPERAND_PCREL";
}
def jaltarget : Operand<OtherVT> {
  let ParserMatchClass = JalTargetAsmOperand;
  let EncoderMethod = "getJumpTargetOpValue";
  let DecoderMethod = "decodeBranchTarget<20>";
  let PrintMethod = "printBranchOperand";
  let OperandType = "OPERAND_PCREL";
}
def calltarget : Operand<i32> {
  let PrintMethod = "printBranchOperand";
}

// Addresses: a register (or frame index) plus a 14-bit byte offset in the local store;
// a register plus a 14-bit word offset in global memory (pointers in address space 1
// are 4 x the word address); a global-register number (address space 2, likewise 4 x).
def AddrLocal : ComplexPattern<iPTR, 2, "selectAddrLocal", [frameindex], []>;
def AddrGlobalMem : ComplexPattern<iPTR, 2, "selectAddrGlobalMem", [], []>;
def AddrGlobalReg : ComplexPattern<iPTR, 1, "selectAddrGlobalReg", [], []>;

//===----------------------------------------------------------------------===//
// Instructions (generated from docs/isa.csv)
//===----------------------------------------------------------------------===//

include "TRaXGenInstrDefs.td"

//===----------------------------------------------------------------------===//
// Code-generation pseudos
//===----------------------------------------------------------------------===//

let Defs = [R2], Uses = [R2] in {
def ADJCALLSTACKDOWN : TRaXPseudo<(outs), (ins i32imm:$amt1, i32imm:$amt2),
                                  [(callseq_start timm:$amt1, timm:$amt2)]>;
def ADJCALLSTACKUP : TRaXPseudo<(outs), (ins i32imm:$amt1, i32imm:$amt2),
                                [(callseq_end timm:$amt1, timm:$amt2)]>;
}

// jal ra, func / jalr ra, rs1, 0.
let isCall = 1, Defs = [R1] in {
def PseudoCALL : TRaXPseudo<(outs), (ins calltarget:$func)>;
def PseudoCALLIndirect : TRaXPseudo<(outs), (ins GPR:$rs1), [(TRaXcall GPR:$rs1)]>;
}
def : Pat<(TRaXcall tglobaladdr:$func), (PseudoCALL tglobaladdr:$func)>;
def : Pat<(TRaXcall texternalsym:$func), (PseudoCALL texternalsym:$func)>;

// jalr zero, ra, 0.
let isReturn = 1, isTerminator = 1, isBarrier = 1 in
def PseudoRET : TRaXPseudo<(outs), (ins), [(TRaXret)]>;

// jal zero, target (reaches +-512K instructions, further than a conditional branch).
let isBranch = 1, isTerminator = 1, isBarrier = 1 in
def PseudoBR : TRaXPseudo<(outs), (ins brtarget:$target), [(br bb:$target)]>;

// jalr zero, rs1, 0.
let isBranch = 1, isTerminator = 1, isBarrier = 1, isIndirectBranch = 1 in
def PseudoBRIND : TRaXPseudo<(outs), (ins GPR:$rs1), [(brind GPR:$rs1)]>;

// llvm.trap: the all-zero word, which is always an illegal instruction, so the run
// stops with a fault report at this address (docs/isa.md "Instruction encoding").
let isTerminator = 1, isBarrier = 1, hasSideEffects = 1 in
def PseudoTRAP : TRaXPseudo<(outs), (ins), [(trap)]>;
def : Pat<(debugtrap), (PseudoTRAP)>;

// TRaX has no conditional move: selects become a branch diamond after ISel
// (TRaXTargetLowering::EmitInstrWithCustomInserter).
let usesCustomInserter = 1 in
def Select_GPR : TRaXPseudo<(outs GPR:$dst),
                            (ins GPR:$lhs, GPR:$rhs, i32imm:$cc, GPR:$t, GPR:$f)>;
def : Pat<(i32 (TRaXselectcc GPR:$lhs, GPR:$rhs, (i32 timm:$cc), (i32 GPR:$t), GPR:$f)),
          (Select_GPR GPR:$lhs, GPR:$rhs, timm:$cc, GPR:$t, GPR:$f)>;
def : Pat<(f32 (TRaXselectcc GPR:$lhs, GPR:$rhs, (i32 timm:$cc), (f32 GPR:$t), GPR:$f)),
          (Select_GPR GPR:$lhs, GPR:$rhs, timm:$cc, GPR:$t, GPR:$f)>;

//===----------------------------------------------------------------------===//
// Integer arithmetic and logic
//===----------------------------------------------------------------------===//

class PatRR<SDPatternOperator op, TRaXInst inst>
    : Pat<(i32 (op (i32 GPR:$a), (i32 GPR:$b))), (inst GPR:$a, GPR:$b)>;
class PatRI<SDPatternOperator op, TRaXInst inst, ImmLeaf immop>
    : Pat<(i32 (op (i32 GPR:$a), immop:$imm)), (inst GPR:$a, immop:$imm)>;

def : PatRR<add, ADD>;
def : PatRR<sub, SUB>;
def : PatRR<and, AND>;
def : PatRR<or, OR>;
def : PatRR<xor, XOR>;
// Register shifts read the low 5 bits of the amount: masks and multiples of 32 on it
// are dropped (TRaXDAGToDAGISel::selectShiftAmount).
def ShiftAmount : ComplexPattern<i32, 1, "selectShiftAmount", [], []>;
class ShiftOp<SDPatternOperator op>
    : PatFrag<(ops node:$value, node:$amount),
              (op node:$value, (i32 (ShiftAmount node:$amount)))>;
def : PatRR<ShiftOp<shl>, SLL>;
def : PatRR<ShiftOp<srl>, SRL>;
def : PatRR<ShiftOp<sra>, SRA>;
def : PatRR<mul, MUL>;
def : PatRR<mulhs, MULH>;
def : PatRR<mulhu, MULHU>;
def : PatRR<sdiv, DIV>;
def : PatRR<udiv, DIVU>;
def : PatRR<srem, REM>;
def : PatRR<urem, REMU>;

def : PatRI<add, ADDI, simm14>;
def : PatRI<and, ANDI, simm14>;
def : PatRI<or, ORI, simm14>;
def : PatRI<xor, XORI, simm14>;
def : PatRI<shl, SLLI, uimm5>;
def : PatRI<srl, SRLI, uimm5>;
def : PatRI<sra, SRAI, uimm5>;

// Global addresses in the local store: lui %hi + addi %lo (lo is never negative).
def : Pat<(TRaXhi tglobaladdr:$g), (LUI tglobaladdr:$g)>;
def : Pat<(TRaXhi texternalsym:$g), (LUI texternalsym:$g)>;
def : Pat<(TRaXhi tblockaddress:$g), (LUI tblockaddress:$g)>;
def : Pat<(TRaXhi tjumptable:$g), (LUI tjumptable:$g)>;
def : Pat<(TRaXhi tconstpool:$g), (LUI tconstpool:$g)>;
def : Pat<(add GPR:$hi, (TRaXlo tglobaladdr:$g)), (ADDI GPR:$hi, tglobaladdr:$g)>;
def : Pat<(add GPR:$hi, (TRaXlo texternalsym:$g)), (ADDI GPR:$hi, texternalsym:$g)>;
def : Pat<(add GPR:$hi, (TRaXlo tblockaddress:$g)), (ADDI GPR:$hi, tblockaddress:$g)>;
def : Pat<(add GPR:$hi, (TRaXlo tjumptable:$g)), (ADDI GPR:$hi, tjumptable:$g)>;
def : Pat<(add GPR:$hi, (TRaXlo tconstpool:$g)), (ADDI GPR:$hi, tconstpool:$g)>;

//===----------------------------------------------------------------------===//
// Integer comparisons (results 0 or 1)
//===----------------------------------------------------------------------===//

def : Pat<(i32 (setlt (i32 GPR:$a), (i32 GPR:$b))), (SLT GPR:$a, GPR:$b)>;
def : Pat<(i32 (setult (i32 GPR:$a), (i32 GPR:$b))), (SLTU GPR:$a, GPR:$b)>;
def : Pat<(i32 (setgt (i32 GPR:$a), (i32 GPR:$b))), (SLT GPR:$b, GPR:$a)>;
def : Pat<(i32 (setugt (i32 GPR:$a), (i32 GPR:$b))), (SLTU GPR:$b, GPR:$a)>;
def : Pat<(i32 (setge (i32 GPR:$a), (i32 GPR:$b))), (XORI (SLT GPR:$a, GPR:$b), 1)>;
def : Pat<(i32 (setuge (i32 GPR:$a), (i32 GPR:$b))), (XORI (SLTU GPR:$a, GPR:$b), 1)>;
def : Pat<(i32 (setle (i32 GPR:$a), (i32 GPR:$b))), (XORI (SLT GPR:$b, GPR:$a), 1)>;
def : Pat<(i32 (setule (i32 GPR:$a), (i32 GPR:$b))), (XORI (SLTU GPR:$b, GPR:$a), 1)>;
def : Pat<(i32 (setlt (i32 GPR:$a), simm14:$imm)), (SLTI GPR:$a, simm14:$imm)>;
def : Pat<(i32 (setult (i32 GPR:$a), simm14:$imm)), (SLTIU GPR:$a, simm14:$imm)>;
def : Pat<(i32 (seteq (i32 GPR:$a), 0)), (SLTIU GPR:$a, 1)>;
def : Pat<(i32 (setne (i32 GPR:$a), 0)), (SLTU (i32 R0), GPR:$a)>;
def : Pat<(i32 (seteq (i32 GPR:$a), (i32 GPR:$b))), (SLTIU (XOR GPR:$a, GPR:$b), 1)>;
def : Pat<(i32 (setne (i32 GPR:$a), (i32 GPR:$b))), (SLTU (i32 R0), (XOR GPR:$a, GPR:$b))>;

//===----------------------------------------------------------------------===//
// Branches
//===----------------------------------------------------------------------===//

class BrccPat<PatFrag cc, TRaXInst inst>
    : Pat<(brcond (i32 (cc (i32 GPR:$a), (i32 GPR:$b))), bb:$target),
          (inst GPR:$a, GPR:$b, bb:$target)>;
class BrccSwapPat<PatFrag cc, TRaXInst inst>
    : Pat<(brcond (i32 (cc (i32 GPR:$a), (i32 GPR:$b))), bb:$target),
          (inst GPR:$b, GPR:$a, bb:$target)>;
def : BrccPat<seteq, BEQ>;
def : BrccPat<setne, BNE>;
def : BrccPat<setlt, BLT>;
def : BrccPat<setge, BGE>;
def : BrccPat<setult, BLTU>;
def : BrccPat<setuge, BGEU>;
def : BrccSwapPat<setgt, BLT>;
def : BrccSwapPat<setle, BGE>;
def : BrccSwapPat<setugt, BLTU>;
def : BrccSwapPat<setule, BGEU>;
def : Pat<(brcond (i32 GPR:$c), bb:$target), (BNE GPR:$c, (i32 R0), bb:$target)>;
// Comparisons with the constants the DAG likes (x > -1, x < 1) use the zero register.
def : Pat<(brcond (i32 (setgt (i32 GPR:$a), -1)), bb:$target),
          (BGE GPR:$a, (i32 R0), bb:$target)>;
def : Pat<(brcond (i32 (setlt (i32 GPR:$a), 1)), bb:$target),
          (BGE (i32 R0), GPR:$a, bb:$target)>;
// Branch on a negated boolean (an FP compare whose inverse TRaX lacks).
def xor_bool : PatFrag<(ops node:$a, node:$b), (xor node:$a, node:$b), [{
  return CurDAG->MaskedValueIsZero(N->getOperand(0), APInt::getHighBitsSet(32, 31));
}]>;
def : Pat<(brcond (i32 (xor_bool GPR:$c, 1)), bb:$target),
          (BEQ GPR:$c, (i32 R0), bb:$target)>;

//===----------------------------------------------------------------------===//
// Local store
//===----------------------------------------------------------------------===//

class LocalLoad<PatFrag op>
    : PatFrag<(ops node:$ptr), (op node:$ptr),
              [{ return cast<MemSDNode>(N)->getAddressSpace() == 0; }]>;
class LocalStore<PatFrag op>
    : PatFrag<(ops node:$val, node:$ptr), (op node:$val, node:$ptr),
              [{ return cast<MemSDNode>(N)->getAddressSpace() == 0; }]>;

def : Pat<(i32 (LocalLoad<load> (AddrLocal (i32 GPR:$b), simm14:$o))), (LW GPR:$b, simm14:$o)>;
def : Pat<(f32 (LocalLoad<load> (AddrLocal (i32 GPR:$b), simm14:$o))), (LW GPR:$b, simm14:$o)>;
def : Pat<(i32 (LocalLoad<sextloadi8> (AddrLocal (i32 GPR:$b), simm14:$o))), (LB GPR:$b, simm14:$o)>;
def : Pat<(i32 (LocalLoad<zextloadi8> (AddrLocal (i32 GPR:$b), simm14:$o))), (LBU GPR:$b, simm14:$o)>;
def : Pat<(i32 (LocalLoad<extloadi8> (AddrLocal (i32 GPR:$b), simm14:$o))), (LBU GPR:$b, simm14:$o)>;
def : Pat<(i32 (LocalLoad<sextloadi16> (AddrLocal (i32 GPR:$b), simm14:$o))), (LH GPR:$b, simm14:$o)>;
def : Pat<(i32 (LocalLoad<zextloadi16> (AddrLocal (i32 GPR:$b), simm14:$o))), (LHU GPR:$b, simm14:$o)>;
def : Pat<(i32 (LocalLoad<extloadi16> (AddrLocal (i32 GPR:$b), simm14:$o))), (LHU GPR:$b, simm14:$o)>;
def : Pat<(i32 (LocalLoad<zextloadi1> (AddrLocal (i32 GPR:$b), simm14:$o))), (LBU GPR:$b, simm14:$o)>;
def : Pat<(i32 (LocalLoad<extloadi1> (AddrLocal (i32 GPR:$b), simm14:$o))), (LBU GPR:$b, simm14:$o)>;

def : Pat<(LocalStore<store> (i32 GPR:$v), (AddrLocal (i32 GPR:$b), simm14:$o)),
          (SW GPR:$v, GPR:$b, simm14:$o)>;
def : Pat<(LocalStore<store> (f32 GPR:$v), (AddrLocal (i32 GPR:$b), simm14:$o)),
          (SW GPR:$v, GPR:$b, simm14:$o)>;
def : Pat<(LocalStore<truncstorei8> (i32 GPR:$v), (AddrLocal (i32 GPR:$b), simm14:$o)),
          (SB GPR:$v, GPR:$b, simm14:$o)>;
def : Pat<(LocalStore<truncstorei16> (i32 GPR:$v), (AddrLocal (i32 GPR:$b), simm14:$o)),
          (SH GPR:$v, GPR:$b, simm14:$o)>;

//===----------------------------------------------------------------------===//
// Global memory (address space 1) and global registers (address space 2)
//===----------------------------------------------------------------------===//

class GlobalMemLoad<PatFrag op>
    : PatFrag<(ops node:$ptr), (op node:$ptr),
              [{ return cast<MemSDNode>(N)->getAddressSpace() == 1; }]>;
class GlobalMemStore<PatFrag op>
    : PatFrag<(ops node:$val, node:$ptr), (op node:$val, node:$ptr),
              [{ return cast<MemSDNode>(N)->getAddressSpace() == 1; }]>;
class GlobalRegOp<PatFrag op>
    : PatFrag<(ops node:$ptr), (op node:$ptr),
              [{ return cast<MemSDNode>(N)->getAddressSpace() == 2; }]>;
class GlobalRegOp2<SDPatternOperator op>
    : PatFrag<(ops node:$a, node:$b), (op node:$a, node:$b),
              [{ return cast<MemSDNode>(N)->getAddressSpace() == 2; }]>;

def : Pat<(i32 (GlobalMemLoad<load> (AddrGlobalMem (i32 GPR:$b), simm14:$o))),
          (LDG GPR:$b, simm14:$o)>;
def : Pat<(f32 (GlobalMemLoad<load> (AddrGlobalMem (i32 GPR:$b), simm14:$o))),
          (LDG GPR:$b, simm14:$o)>;
def : Pat<(GlobalMemStore<store> (i32 GPR:$v), (AddrGlobalMem (i32 GPR:$b), simm14:$o)),
          (STG GPR:$v, GPR:$b, simm14:$o)>;
def : Pat<(GlobalMemStore<store> (f32 GPR:$v), (AddrGlobalMem (i32 GPR:$b), simm14:$o)),
          (STG GPR:$v, GPR:$b, simm14:$o)>;

// atomicrmw add 1 / sub 1 / add v / uinc_wrap, atomic or plain load and store.
def : Pat<(i32 (GlobalRegOp2<atomic_load_add_i32> (AddrGlobalReg (i32 GPR:$r)), 1)),
          (GINC GPR:$r)>;
def : Pat<(i32 (GlobalRegOp2<atomic_load_add_i32> (AddrGlobalReg (i32 GPR:$r)), -1)),
          (GDEC GPR:$r)>;
def : Pat<(i32 (GlobalRegOp2<atomic_load_sub_i32> (AddrGlobalReg (i32 GPR:$r)), 1)),
          (GDEC GPR:$r)>;
def : Pat<(i32 (GlobalRegOp2<atomic_load_add_i32> (AddrGlobalReg (i32 GPR:$r)), GPR:$v)),
          (GADD GPR:$r, GPR:$v)>;
def : Pat<(i32 (GlobalRegOp2<atomic_load_sub_i32> (AddrGlobalReg (i32 GPR:$r)), GPR:$v)),
          (GADD GPR:$r, (SUB (i32 R0), GPR:$v))>;
// uinc_wrap v: new = old >= v ? 0 : old + 1; gincreset n: new = old + 1 == n ? 0 : old + 1.
def : Pat<(i32 (GlobalRegOp2<atomic_load_uinc_wrap> (AddrGlobalReg (i32 GPR:$r)), GPR:$v)),
          (GINCRESET GPR:$r, (ADDI GPR:$v, 1))>;
def : Pat<(i32 (GlobalRegOp<atomic_load_32> (AddrGlobalReg (i32 GPR:$r)))), (GREAD GPR:$r)>;
def : Pat<(i32 (GlobalRegOp<load> (AddrGlobalReg (i32 GPR:$r)))), (GREAD GPR:$r)>;
def : Pat<(GlobalRegOp2<atomic_store_32> (i32 GPR:$v), (AddrGlobalReg (i32 GPR:$r))),
          (GSET GPR:$r, GPR:$v)>;
def : Pat<(GlobalRegOp2<store> (i32 GPR:$v), (AddrGlobalReg (i32 GPR:$r))),
          (GSET GPR:$r, GPR:$v)>;

//===----------------------------------------------------------------------===//
// Floating point
//===----------------------------------------------------------------------===//

class PatFF<SDPatternOperator op, TRaXInst inst>
    : Pat<(f32 (op (f32 GPR:$a), (f32 GPR:$b))), (inst GPR:$a, GPR:$b)>;
class PatF<SDPatternOperator op, TRaXInst inst>
    : Pat<(f32 (op (f32 GPR:$a))), (inst GPR:$a)>;

def : PatFF<fadd, FADD>;
def : PatFF<fsub, FSUB>;
def : PatFF<fmul, FMUL>;
def : PatFF<fminnum, FMIN>;
def : PatFF<fmaxnum, FMAX>;
def : PatFF<fcopysign, FSGNJ>;
def : PatF<fabs, FABS>;
def : PatF<fneg, FNEG>;
def : PatF<fsqrt, FSQRT>;
def : PatF<TRaXrsqrt, FRSQRT>;
def : PatF<TRaXrcp, FRCP>;

def fpimm_one : FPImmLeaf<f32, [{ return Imm.isExactlyValue(1.0); }]>;
// Fast-math flags that allow a less exact reciprocal.
def fdiv_approx : PatFrag<(ops node:$a, node:$b), (fdiv node:$a, node:$b), [{
  return N->getFlags().hasApproximateFuncs() || N->getFlags().hasAllowReciprocal();
}]>;
def fsqrt_approx : PatFrag<(ops node:$a), (fsqrt node:$a), [{
  return N->getFlags().hasApproximateFuncs() || N->getFlags().hasAllowReciprocal();
}]>;

// 1 / x rounded once is exactly frcp; without +approx, 1 / sqrt(x) may only become the
// (correctly rounded) frsqrt when the fast-math flags allow dropping a rounding.
def : PatFF<fdiv, FDIV>;
let AddedComplexity = 10 in {
def : Pat<(f32 (fdiv fpimm_one, (f32 GPR:$a))), (FRCP GPR:$a)>;
def : Pat<(f32 (fdiv_approx fpimm_one, (f32 (fsqrt GPR:$a)))), (FRSQRT GPR:$a)>;
def : Pat<(f32 (fdiv fpimm_one, (f32 (fsqrt_approx GPR:$a)))), (FRSQRT GPR:$a)>;
}
let Predicates = [HasApprox], AddedComplexity = 20 in {
def : Pat<(f32 (fdiv_approx (f32 GPR:$a), (f32 GPR:$b))), (FDIVA GPR:$a, GPR:$b)>;
def : Pat<(f32 (fdiv_approx fpimm_one, (f32 GPR:$a))), (FRCPA GPR:$a)>;
def : Pat<(f32 (fdiv_approx fpimm_one, (f32 (fsqrt GPR:$a)))), (FRSQRTA GPR:$a)>;
def : Pat<(f32 (fdiv fpimm_one, (f32 (fsqrt_approx GPR:$a)))), (FRSQRTA GPR:$a)>;
def : PatF<TRaXrsqrt, FRSQRTA>;
def : PatF<TRaXrcp, FRCPA>;
}

let Predicates = [HasFma] in {
def : Pat<(f32 (fma GPR:$a, GPR:$b, GPR:$c)), (FMADD GPR:$a, GPR:$b, GPR:$c)>;
def : Pat<(f32 (fma GPR:$a, GPR:$b, (fneg GPR:$c))), (FMSUB GPR:$a, GPR:$b, GPR:$c)>;
def : Pat<(f32 (fneg (fma GPR:$a, GPR:$b, GPR:$c))), (FNMADD GPR:$a, GPR:$b, GPR:$c)>;
def : Pat<(f32 (fma (fneg GPR:$a), GPR:$b, (fneg GPR:$c))),
          (FNMADD GPR:$a, GPR:$b, GPR:$c)>;
def : Pat<(f32 (fma (fneg GPR:$a), GPR:$b, GPR:$c)), (FNMSUB GPR:$a, GPR:$b, GPR:$c)>;
def : Pat<(f32 (fneg (fma GPR:$a, GPR:$b, (fneg GPR:$c)))),
          (FNMSUB GPR:$a, GPR:$b, GPR:$c)>;
}

// Compares write 0 or 1 to an integer register; a NaN operand gives 0.
def : Pat<(i32 (setoeq (f32 GPR:$a), GPR:$b)), (FEQ GPR:$a, GPR:$b)>;
def : Pat<(i32 (seteq (f32 GPR:$a), GPR:$b)), (FEQ GPR:$a, GPR:$b)>;
def : Pat<(i32 (setolt (f32 GPR:$a), GPR:$b)), (FLT GPR:$a, GPR:$b)>;
def : Pat<(i32 (setlt (f32 GPR:$a), GPR:$b)), (FLT GPR:$a, GPR:$b)>;
def : Pat<(i32 (setole (f32 GPR:$a), GPR:$b)), (FLE GPR:$a, GPR:$b)>;
def : Pat<(i32 (setle (f32 GPR:$a), GPR:$b)), (FLE GPR:$a, GPR:$b)>;

def : Pat<(i32 (fp_to_sint (f32 GPR:$a))), (FCVT_W_S GPR:$a)>;
def : Pat<(i32 (fp_to_uint (f32 GPR:$a))), (FCVT_WU_S GPR:$a)>;
def : Pat<(f32 (sint_to_fp (i32 GPR:$a))), (FCVT_S_W GPR:$a)>;
def : Pat<(f32 (uint_to_fp (i32 GPR:$a))), (FCVT_S_WU GPR:$a)>;

// i32 and f32 share the register file: a bitcast is free.
def : Pat<(f32 (bitconvert (i32 GPR:$a))), (COPY_TO_REGCLASS GPR:$a, GPR)>;
def : Pat<(i32 (bitconvert (f32 GPR:$a))), (COPY_TO_REGCLASS GPR:$a, GPR)>;

//===----------------------------------------------------------------------===//
// TRaX operations
//===----------------------------------------------------------------------===//

def : Pat<(TRaXthreadid), (THREADID)>;
def : Pat<(TRaXcoreid), (COREID)>;
def : Pat<(TRaXl2id), (L2ID)>;
def : Pat<(TRaXrand), (RAND)>;
def : Pat<(TRaXclock), (CLOCK)>;
def : Pat<(TRaXprinti GPR:$a), (PRINTI GPR:$a)>;
def : Pat<(TRaXprintf GPR:$a), (PRINTF GPR:$a)>;
def : Pat<(TRaXprint GPR:$fmt, GPR:$args), (PRINT GPR:$fmt, GPR:$args)>;
def : Pat<(TRaXbarrier), (BARRIER)>;
def : Pat<(TRaXsemacq GPR:$s), (SEMACQ GPR:$s)>;
def : Pat<(TRaXsemrel GPR:$s), (SEMREL GPR:$s)>;
def : Pat<(TRaXhalt), (HALT)>;
def : Pat<(TRaXgincreset GPR:$r, GPR:$limit), (GINCRESET GPR:$r, GPR:$limit)>;
