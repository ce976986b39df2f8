//===-- TRaXDisassembler.cpp - Decode TRaX instruction words --------------===//
//
// Decodes 32-bit little-endian words with the TableGen decoder tables, which
// come from the same instruction definitions (generated from docs/isa.csv) as
// the encoder. Unused fields are fixed to zero in those definitions, so a word
// with a non-zero unused field does not decode: it is an illegal instruction
// (docs/isa.md "Instruction encoding").
//
//===----------------------------------------------------------------------===//

#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "TargetInfo/TRaXTargetInfo.h"

#include "llvm/MC/MCContext.h"
#include "llvm/MC/MCDecoderOps.h"
#include "llvm/MC/MCDisassembler/MCDisassembler.h"
#include "llvm/MC/MCInst.h"
#include "llvm/MC/MCRegister.h"
#include "llvm/MC/MCSubtargetInfo.h"
#include "llvm/MC/TargetRegistry.h"
#include "llvm/Support/Endian.h"
#include "llvm/Support/MathExtras.h"

using namespace llvm;

// The generated decoder tables use LLVM_DEBUG, which needs this in builds without NDEBUG.
#define DEBUG_TYPE "trax-disassembler"

using DecodeStatus = MCDisassembler::DecodeStatus;

namespace {

class TRaXDisassembler : public MCDisassembler {
public:
  TRaXDisassembler(const MCSubtargetInfo &STI, MCContext &Ctx)
      : MCDisassembler(STI, Ctx) {}

  DecodeStatus getInstruction(MCInst &Instr, uint64_t &Size,
                              ArrayRef<uint8_t> Bytes, uint64_t Address,
                              raw_ostream &CStream) const override;
};

} // namespace

// Register numbers 0..63 in encoding order (the register enum is not guaranteed
// to be).
static const MCPhysReg GPRByEncoding[64] = {
#define R(N) TRaX::R##N
    R(0),  R(1),  R(2),  R(3),  R(4),  R(5),  R(6),  R(7),  R(8),  R(9),  R(10),
    R(11), R(12), R(13), R(14), R(15), R(16), R(17), R(18), R(19), R(20), R(21),
    R(22), R(23), R(24), R(25), R(26), R(27), R(28), R(29), R(30), R(31), R(32),
    R(33), R(34), R(35), R(36), R(37), R(38), R(39), R(40), R(41), R(42), R(43),
    R(44), R(45), R(46), R(47), R(48), R(49), R(50), R(51), R(52), R(53), R(54),
    R(55), R(56), R(57), R(58), R(59), R(60), R(61), R(62), R(63),
#undef R
};

static DecodeStatus DecodeGPRRegisterClass(MCInst &Inst, uint64_t RegNo,
                                           uint64_t Address,
                                           const MCDisassembler *Decoder) {
  if (RegNo >= 64)
    return MCDisassembler::Fail;
  Inst.addOperand(MCOperand::createReg(GPRByEncoding[RegNo]));
  return MCDisassembler::Success;
}

template <unsigned N>
static DecodeStatus decodeSImmOperand(MCInst &Inst, uint64_t Imm,
                                      int64_t Address,
                                      const MCDisassembler *Decoder) {
  if (!isUInt<N>(Imm))
    return MCDisassembler::Fail;
  Inst.addOperand(MCOperand::createImm(SignExtend64<N>(Imm)));
  return MCDisassembler::Success;
}

template <unsigned N>
static DecodeStatus decodeUImmOperand(MCInst &Inst, uint64_t Imm,
                                      int64_t Address,
                                      const MCDisassembler *Decoder) {
  if (!isUInt<N>(Imm))
    return MCDisassembler::Fail;
  Inst.addOperand(MCOperand::createImm(Imm));
  return MCDisassembler::Success;
}

// Branch and jal fields count words from the branch; the operand keeps that
// count (as the encoder and the instruction printer expect).
template <unsigned N>
static DecodeStatus decodeBranchTarget(MCInst &Inst, uint64_t Imm,
                                       int64_t Address,
                                       const MCDisassembler *Decoder) {
  if (!isUInt<N>(Imm))
    return MCDisassembler::Fail;
  int64_t Words = SignExtend64<N>(Imm);
  if (!Decoder->tryAddingSymbolicOperand(Inst, Address + 4 * Words, Address,
                                         /*IsBranch=*/true, /*Offset=*/0,
                                         /*OpSize=*/0,
                                         /*InstSize=*/4))
    Inst.addOperand(MCOperand::createImm(Words));
  return MCDisassembler::Success;
}

#include "TRaXGenDisassemblerTables.inc"

DecodeStatus TRaXDisassembler::getInstruction(MCInst &Instr, uint64_t &Size,
                                              ArrayRef<uint8_t> Bytes,
                                              uint64_t Address,
                                              raw_ostream &CStream) const {
  if (Bytes.size() < 4) {
    Size = Bytes.size();
    return MCDisassembler::Fail;
  }
  Size = 4;
  uint32_t Word = support::endian::read32le(Bytes.data());
  return decodeInstruction(DecoderTableTRaX32, Instr, Word, Address, this, STI);
}

static MCDisassembler *createTRaXDisassembler(const Target &T,
                                              const MCSubtargetInfo &STI,
                                              MCContext &Ctx) {
  return new TRaXDisassembler(STI, Ctx);
}

extern "C" LLVM_EXTERNAL_VISIBILITY void LLVMInitializeTRaXDisassembler() {
  TargetRegistry::RegisterMCDisassembler(getTheTRaXTarget(),
                                         createTRaXDisassembler);
}
