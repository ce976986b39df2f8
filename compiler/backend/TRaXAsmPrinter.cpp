//===-- TRaXAsmPrinter.cpp - TRaX machine code to MC ----------------------===//
//
// Lowers MachineInstrs to MCInsts (expanding the call/return/branch pseudos to jal and
// jalr) and hands them to the assembly or object streamer.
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

extern "C" LLVM_EXTERNAL_VISIBILITY void LLVMInitializeTRaXAsmPrinter() {
  RegisterAsmPrinter<TRaXAsmPrinter> X(getTheTRaXTarget());
}
