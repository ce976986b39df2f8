//===-- TRaXInstPrinter.cpp - Print TRaX MCInsts as assembly --------------===//

#include "MCTargetDesc/TRaXInstPrinter.h"
#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "llvm/MC/MCAsmInfo.h"
#include "llvm/MC/MCExpr.h"
#include "llvm/MC/MCInst.h"
#include "llvm/MC/MCRegisterInfo.h"
#include "llvm/MC/MCSubtargetInfo.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Support/raw_ostream.h"

using namespace llvm;

#define DEBUG_TYPE "asm-printer"

static cl::opt<bool>
    NumericRegs("trax-numeric-regs", cl::Hidden, cl::init(false),
                cl::desc("Print TRaX registers as r0..r63, not software names"));

#include "TRaXGenAsmWriter.inc"

void TRaXInstPrinter::printInst(const MCInst *MI, uint64_t Address,
                                StringRef Annot, const MCSubtargetInfo &STI,
                                raw_ostream &O) {
  printInstruction(MI, Address, STI, O);
  printAnnotation(O, Annot);
}

void TRaXInstPrinter::printRegName(raw_ostream &O, MCRegister Reg) const {
  O << (NumericRegs ? getRegisterName(Reg)
                    : getRegisterName(Reg, TRaX::ABIRegAltName));
}

void TRaXInstPrinter::printOperand(const MCInst *MI, unsigned OpNo,
                                   const MCSubtargetInfo &STI, raw_ostream &O) {
  const MCOperand &MO = MI->getOperand(OpNo);
  if (MO.isReg()) {
    printRegName(O, MO.getReg());
    return;
  }
  if (MO.isImm()) {
    O << MO.getImm();
    return;
  }
  assert(MO.isExpr() && "unknown operand kind");
  MO.getExpr()->print(O, &MAI);
}

// A symbolic target prints as the symbol. A numeric target is a word offset from the
// branch; with an address (disassembly) it prints as the absolute byte address.
void TRaXInstPrinter::printBranchOperand(const MCInst *MI, uint64_t Address,
                                         unsigned OpNo,
                                         const MCSubtargetInfo &STI,
                                         raw_ostream &O) {
  const MCOperand &MO = MI->getOperand(OpNo);
  if (!MO.isImm())
    return printOperand(MI, OpNo, STI, O);
  if (PrintBranchImmAsAddress)
    O << formatHex(uint64_t(Address + 4 * MO.getImm()) & 0xffffffffu);
  else
    O << MO.getImm();
}
