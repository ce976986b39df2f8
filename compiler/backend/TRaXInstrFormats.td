//===-- TRaXInstrFormats.td - TRaX instruction formats -----*- tablegen -*-===//
//
// The encodings of docs/isa.md "Instruction encoding". Fields an instruction does not
// use are fixed to zero, so the disassembler rejects words where they are not.
//
//===----------------------------------------------------------------------===//

class TRaXInst<dag outs, dag ins, string opcodestr, string argstr,
               list<dag> pattern = []> : Instruction {
  field bits<32> Inst;
  // Every bit is significant: no soft-fail encodings.
  field bits<32> SoftFail = 0;
  let Size = 4;
  let Namespace = "TRaX";
  let DecoderNamespace = "TRaX";
  let OutOperandList = outs;
  let InOperandList = ins;
  let AsmString = !if(!empty(argstr), opcodestr, opcodestr # "\t" # argstr);
  let Pattern = pattern;
}

// R family (opcode 0x01): funct in [31:24]; useRd/useRs1/useRs2 say which register
// fields the sub-format (R, R1, RA, RD, RS, RP, R0) uses; the others are zero.
class TRaXR<bits<8> funct, bit useRd, bit useRs1, bit useRs2, dag outs, dag ins,
            string opcodestr, string argstr>
    : TRaXInst<outs, ins, opcodestr, argstr> {
  bits<6> rd;
  bits<6> rs1;
  bits<6> rs2;
  let Inst{31-24} = funct;
  let Inst{23-18} = !if(useRs2, rs2, 0);
  let Inst{17-12} = !if(useRs1, rs1, 0);
  let Inst{11-6} = !if(useRd, rd, 0);
  let Inst{5-0} = 0x01;
}

class TRaXR4<bits<6> op, dag outs, dag ins, string opcodestr, string argstr>
    : TRaXInst<outs, ins, opcodestr, argstr> {
  bits<6> rd;
  bits<6> rs1;
  bits<6> rs2;
  bits<6> rs3;
  let Inst{31-30} = 0;
  let Inst{29-24} = rs3;
  let Inst{23-18} = rs2;
  let Inst{17-12} = rs1;
  let Inst{11-6} = rd;
  let Inst{5-0} = op;
}

class TRaXI<bits<6> op, dag outs, dag ins, string opcodestr, string argstr>
    : TRaXInst<outs, ins, opcodestr, argstr> {
  bits<6> rd;
  bits<6> rs1;
  bits<14> imm;
  let Inst{31-18} = imm;
  let Inst{17-12} = rs1;
  let Inst{11-6} = rd;
  let Inst{5-0} = op;
}

// I format with a 5-bit shift amount: imm[13:5] must be zero.
class TRaXISh<bits<6> op, dag outs, dag ins, string opcodestr, string argstr>
    : TRaXInst<outs, ins, opcodestr, argstr> {
  bits<6> rd;
  bits<6> rs1;
  bits<5> imm;
  let Inst{31-23} = 0;
  let Inst{22-18} = imm;
  let Inst{17-12} = rs1;
  let Inst{11-6} = rd;
  let Inst{5-0} = op;
}

class TRaXS<bits<6> op, dag outs, dag ins, string opcodestr, string argstr>
    : TRaXInst<outs, ins, opcodestr, argstr> {
  bits<6> rs2;
  bits<6> rs1;
  bits<14> imm;
  let Inst{31-18} = imm;
  let Inst{17-12} = rs1;
  let Inst{11-6} = rs2;
  let Inst{5-0} = op;
}

class TRaXB<bits<6> op, dag outs, dag ins, string opcodestr, string argstr>
    : TRaXInst<outs, ins, opcodestr, argstr> {
  bits<6> rs1;
  bits<6> rs2;
  bits<14> target;
  let Inst{31-18} = target;
  let Inst{17-12} = rs2;
  let Inst{11-6} = rs1;
  let Inst{5-0} = op;
}

class TRaXU<bits<6> op, dag outs, dag ins, string opcodestr, string argstr>
    : TRaXInst<outs, ins, opcodestr, argstr> {
  bits<6> rd;
  bits<20> imm;
  let Inst{31-12} = imm;
  let Inst{11-6} = rd;
  let Inst{5-0} = op;
}

class TRaXJ<bits<6> op, dag outs, dag ins, string opcodestr, string argstr>
    : TRaXInst<outs, ins, opcodestr, argstr> {
  bits<6> rd;
  bits<20> target;
  let Inst{31-12} = target;
  let Inst{11-6} = rd;
  let Inst{5-0} = op;
}

// Code-generation-only instructions, expanded before emission.
class TRaXPseudo<dag outs, dag ins, list<dag> pattern = [], string asm = "">
    : TRaXInst<outs, ins, asm, "", pattern> {
  let isPseudo = 1;
  let isCodeGenOnly = 1;
}

// The scheduling class of an instruction is its functional unit (docs/isa.csv `unit`).
class TRaXUnitWrite<string unit, int latency> : SchedWrite {
  string Unit = unit;
  int UnitLatency = latency;
}
