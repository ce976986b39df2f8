//===-- TRaXAsmPrinter.cpp - TRaX machine code to MC ----------------------===//
//
// Lowers MachineInstrs to MCInsts (expanding the call/return/branch pseudos to jal and
// jalr) and hands them to the assembly or object streamer; prints the operands of
// inline assembly (%0, %z0, %i0, %a0, memory operands as imm(reg)).
//
//===----------------------------------------------------------------------===//

#include "MCTargetDesc/TRaXBaseInfo.h"
#include "MCTargetDesc/TRaXInstPrinter.h"
#include "MCTargetDesc/TRaXMCExpr.h"
#include "TRaX.h"
#include "TRaXTargetMachine.h"
#include "TargetInfo/TRaXTargetInfo.h"
#include "llvm/CodeGen/AsmPrinter.h"
#include "llvm/CodeGen/MachineInstr.h"
#include "llvm/CodeGen/MachineModuleInfo.h"
#include "llvm/MC/MCAsmInfo.h"
#include "llvm/MC/MCContext.h"
#include "llvm/MC/MCExpr.h"
#include "llvm/MC/MCInst.h"
#include "llvm/MC/MCStreamer.h"
#include "llvm/MC/TargetRegistry.h"

using namespace llvm;

#define DEBUG_TYPE "asm-printer"

namespace {
class TRaXAsmPrinter : public AsmPrinter {
public:
  TRaXAsmPrinter(TargetMachine &TM, std::unique_ptr<MCStreamer> Streamer)
      : AsmPrinter(TM, std::move(Streamer)) {}

  StringRef getPassName() const override { return "TRaX Assembly Printer"; }

  void emitInstruction(const MachineInstr *MI) override;
  bool PrintAsmOperand(const MachineInstr *MI, unsigned OpNo,
                       const char *ExtraCode, raw_ostream &OS) override;
  bool PrintAsmMemoryOperand(const MachineInstr *MI, unsigned OpNo,
                             const char *ExtraCode, raw_ostream &OS) override;

private:
  MCOperand lowerSymbolOperand(const MachineOperand &MO, MCSymbol *Sym) const;
  bool lowerOperand(const MachineOperand &MO, MCOperand &MCOp) const;
  void lowerInstruction(const MachineInstr &MI, MCInst &Out) const;
  void emitJump(unsigned Opc, unsigned Rd, MCOperand Target);
};
} // namespace

MCOperand TRaXAsmPrinter::lowerSymbolOperand(const MachineOperand &MO,
                                             MCSymbol *Sym) const {
  MCContext &Ctx = OutContext;
  const MCExpr *Expr = MCSymbolRefExpr::create(Sym, Ctx);
  if (!MO.isJTI() && !MO.isMBB() && MO.getOffset())
    Expr = MCBinaryExpr::createAdd(
        Expr, MCConstantExpr::create(MO.getOffset(), Ctx), Ctx);
  switch (MO.getTargetFlags()) {
  case TRaXII::MO_HI:
    Expr = TRaXMCExpr::create(Expr, TRaXMCExpr::VK_TRaX_HI, Ctx);
    break;
  case TRaXII::MO_LO:
    Expr = TRaXMCExpr::create(Expr, TRaXMCExpr::VK_TRaX_LO, Ctx);
    break;
  default:
    break;
  }
  return MCOperand::createExpr(Expr);
}

bool TRaXAsmPrinter::lowerOperand(const MachineOperand &MO,
                                  MCOperand &MCOp) const {
  switch (MO.getType()) {
  case MachineOperand::MO_Register:
    if (MO.isImplicit())
      return false;
    MCOp = MCOperand::createReg(MO.getReg());
    return true;
  case MachineOperand::MO_Immediate:
    MCOp = MCOperand::createImm(MO.getImm());
    return true;
  case MachineOperand::MO_MachineBasicBlock:
    MCOp = lowerSymbolOperand(MO, MO.getMBB()->getSymbol());
    return true;
  case MachineOperand::MO_GlobalAddress:
    MCOp = lowerSymbolOperand(MO, getSymbol(MO.getGlobal()));
    return true;
  case MachineOperand::MO_ExternalSymbol:
    MCOp = lowerSymbolOperand(MO, GetExternalSymbolSymbol(MO.getSymbolName()));
    return true;
  case MachineOperand::MO_BlockAddress:
    MCOp = lowerSymbolOperand(MO, GetBlockAddressSymbol(MO.getBlockAddress()));
    return true;
  case MachineOperand::MO_JumpTableIndex:
    MCOp = lowerSymbolOperand(MO, GetJTISymbol(MO.getIndex()));
    return true;
  case MachineOperand::MO_ConstantPoolIndex:
    MCOp = lowerSymbolOperand(MO, GetCPISymbol(MO.getIndex()));
    return true;
  case MachineOperand::MO_RegisterMask:
    return false;
  default:
    report_fatal_error("TRaX: unexpected machine operand kind");
  }
}

void TRaXAsmPrinter::lowerInstruction(const MachineInstr &MI, MCInst &Out) const {
  Out.setOpcode(MI.getOpcode());
  for (const MachineOperand &MO : MI.operands()) {
    MCOperand MCOp;
    if (lowerOperand(MO, MCOp))
      Out.addOperand(MCOp);
  }
}

void TRaXAsmPrinter::emitJump(unsigned Opc, unsigned Rd, MCOperand Target) {
  MCInst Inst;
  Inst.setOpcode(Opc);
  Inst.addOperand(MCOperand::createReg(Rd));
  Inst.addOperand(Target);
  if (Opc == TRaX::JALR)
    Inst.addOperand(MCOperand::createImm(0));
  EmitToStreamer(*OutStreamer, Inst);
}

void TRaXAsmPrinter::emitInstruction(const MachineInstr *MI) {
  MCOperand Op;
  switch (MI->getOpcode()) {
  case TRaX::PseudoCALL: // jal ra, func
    lowerOperand(MI->getOperand(0), Op);
    return emitJump(TRaX::JAL, TRaX::R1, Op);
  case TRaX::PseudoCALLIndirect: // jalr ra, rs1, 0
    return emitJump(TRaX::JALR, TRaX::R1,
                    MCOperand::createReg(MI->getOperand(0).getReg()));
  case TRaX::PseudoRET: // jalr zero, ra, 0
    return emitJump(TRaX::JALR, TRaX::R0, MCOperand::createReg(TRaX::R1));
  case TRaX::PseudoBR: // jal zero, target
    lowerOperand(MI->getOperand(0), Op);
    return emitJump(TRaX::JAL, TRaX::R0, Op);
  case TRaX::PseudoTRAP:
    OutStreamer->AddComment("trap: the all-zero word is an illegal instruction");
    OutStreamer->emitIntValue(0, 4);
    return;
  case TRaX::PseudoBRIND: // jalr zero, rs1, 0
    return emitJump(TRaX::JALR, TRaX::R0,
                    MCOperand::createReg(MI->getOperand(0).getReg()));
  default:
    break;
  }
  MCInst Inst;
  lowerInstruction(*MI, Inst);
  EmitToStreamer(*OutStreamer, Inst);
}

static void printRegister(Register Reg, raw_ostream &OS) {
  OS << TRaXInstPrinter::getRegisterName(Reg, TRaX::ABIRegAltName);
}

// Modifiers as RISC-V's: %z0 is `zero` for a constant 0, %i0 is "i" when the
// operand is an immediate (`add%i2` gives addi), %a0 a register as an address
// `0(reg)`; %c0 and %n0 are LLVM's (the constant, its negation). A true result
// is an "invalid operand" error at the user's asm statement.
bool TRaXAsmPrinter::PrintAsmOperand(const MachineInstr *MI, unsigned OpNo,
                                     const char *ExtraCode, raw_ostream &OS) {
  const MachineOperand &MO = MI->getOperand(OpNo);
  if (ExtraCode && ExtraCode[0]) {
    if (ExtraCode[1])
      return true;
    switch (ExtraCode[0]) {
    case 'z':
      if (MO.isImm() && MO.getImm() == 0) {
        printRegister(TRaX::R0, OS);
        return false;
      }
      if (!MO.isReg())
        return true;
      break;
    case 'i':
      if (!MO.isReg())
        OS << 'i';
      return false;
    case 'a':
      if (!MO.isReg())
        return AsmPrinter::PrintAsmOperand(MI, OpNo, ExtraCode, OS);
      OS << "0(";
      printRegister(MO.getReg(), OS);
      OS << ')';
      return false;
    default:
      return AsmPrinter::PrintAsmOperand(MI, OpNo, ExtraCode, OS);
    }
  }
  switch (MO.getType()) {
  case MachineOperand::MO_Register:
    printRegister(MO.getReg(), OS);
    return false;
  case MachineOperand::MO_Immediate:
    OS << MO.getImm();
    return false;
  case MachineOperand::MO_GlobalAddress:
    PrintSymbolOperand(MO, OS);
    return false;
  case MachineOperand::MO_BlockAddress:
  case MachineOperand::MO_ExternalSymbol: {
    MCOperand MCOp;
    if (!lowerOperand(MO, MCOp) || !MCOp.isExpr())
      return true;
    MCOp.getExpr()->print(OS, MAI);
    return false;
  }
  default:
    return true;
  }
}

// A memory operand is a base register and a byte offset (or %lo(sym)), as
// SelectInlineAsmMemoryOperand made it: `imm(reg)`, what lw/sw take.
bool TRaXAsmPrinter::PrintAsmMemoryOperand(const MachineInstr *MI,
                                           unsigned OpNo, const char *ExtraCode,
                                           raw_ostream &OS) {
  if (ExtraCode && ExtraCode[0])
    return true;
  const MachineOperand &Base = MI->getOperand(OpNo);
  if (!Base.isReg() || OpNo + 1 >= MI->getNumOperands())
    return true;
  const MachineOperand &Offset = MI->getOperand(OpNo + 1);
  MCOperand MCOp;
  if (Offset.isImm())
    OS << Offset.getImm();
  else if (lowerOperand(Offset, MCOp) && MCOp.isExpr())
    MCOp.getExpr()->print(OS, MAI);
  else
    return true;
  OS << '(';
  printRegister(Base.getReg(), OS);
  OS << ')';
  return false;
}

extern "C" LLVM_EXTERNAL_VISIBILITY void LLVMInitializeTRaXAsmPrinter() {
  RegisterAsmPrinter<TRaXAsmPrinter> X(getTheTRaXTarget());
}
