// Decoding, encoding and disassembly agree with the table for every
// instruction.
#include "trax/isa/Isa.h"
#include "trax/isa/Disassembler.h"

#include <gtest/gtest.h>

namespace trax::isa {
namespace {

Fields sample(Op op) {
  const InsnInfo &i = info(op);
  Fields f;
  f.op = op;
  if (i.fields & FieldRd)
    f.rd = 5;
  if (i.fields & FieldRs1)
    f.rs1 = 63;
  if (i.fields & FieldRs2)
    f.rs2 = 36;
  if (i.fields & FieldRs3)
    f.rs3 = 12;
  if (i.fields & FieldImm)
    f.imm = i.format == Format::ISH ? 31
            : i.format == Format::U ? 0xfffff
                                    : minImm(i.format);
  return f;
}

TEST(Isa, EveryInstructionRoundTrips) {
  for (unsigned k = 0; k < NumOps; ++k) {
    Op op = static_cast<Op>(k);
    Fields f = sample(op);
    uint32_t w = encode(f);
    EXPECT_EQ(w & 63, info(op).opcode) << info(op).mnemonic;
    auto d = decode(w);
    ASSERT_TRUE(d) << info(op).mnemonic;
    EXPECT_EQ(d->op, op);
    EXPECT_EQ(d->rd, f.rd);
    EXPECT_EQ(d->rs1, f.rs1);
    EXPECT_EQ(d->rs2, f.rs2);
    EXPECT_EQ(d->rs3, f.rs3);
    EXPECT_EQ(d->imm, f.imm) << info(op).mnemonic;
    if (info(op).format != Format::R4 && info(op).opcode == 1)
      EXPECT_EQ(w >> 24, info(op).funct);
    // Unused fields set: illegal.
    for (unsigned bit = 6; bit < 32; ++bit) {
      auto alt = decode(w ^ (1u << bit));
      if (alt && alt->op == op) {
        Fields g = *alt;
        EXPECT_NE(encode(g), w) << info(op).mnemonic << " ignores bit " << bit;
      }
    }
  }
}

TEST(Isa, CanonicalDisassembly) {
  EXPECT_EQ(disassemble(encode({Op::ADD, 4, 5, 63, 0, 0})), "add a0, a1, s27");
  EXPECT_EQ(disassemble(encode({Op::ADDI, 2, 2, 0, 0, -16})),
            "addi sp, sp, -16");
  EXPECT_EQ(disassemble(encode({Op::LW, 12, 3, 0, 0, 8})), "lw t0, 8(fp)");
  EXPECT_EQ(disassemble(encode({Op::SW, 0, 2, 1, 0, -4})), "sw ra, -4(sp)");
  EXPECT_EQ(disassemble(encode({Op::BNE, 0, 4, 0, 0, -3})), "bne a0, zero, -3");
  EXPECT_EQ(disassemble(encode({Op::JAL, 1, 0, 0, 0, 100})), "jal ra, 100");
  EXPECT_EQ(disassemble(encode({Op::LUI, 5, 0, 0, 0, 0x12345})),
            "lui a1, 74565");
  EXPECT_EQ(disassemble(encode({Op::GINC, 4, 0, 0, 0, 0})), "ginc a0, (zero)");
  EXPECT_EQ(disassemble(encode({Op::GSET, 0, 6, 7, 0, 0})), "gset a3, (a2)");
  EXPECT_EQ(disassemble(encode({Op::BARRIER})), "barrier");
  EXPECT_EQ(disassemble(encode({Op::FCVT_S_W, 40, 12, 0, 0, 0})),
            "fcvt.s.w s4, t0");
  EXPECT_EQ(disassemble(encode({Op::FMADD, 4, 5, 6, 7, 0})),
            "fmadd a0, a1, a2, a3");
  EXPECT_EQ(disassemble(0u), ".word 0x00000000");
}

TEST(Isa, RejectsBadWordsAndOperands) {
  EXPECT_FALSE(decode(0));
  EXPECT_FALSE(decode(0x3f)); // unassigned opcode
  uint32_t slli = encode({Op::SLLI, 4, 4, 0, 0, 3});
  EXPECT_FALSE(decode((slli & 0x3ffff) | (32u << 18))); // shift amount 32
  EXPECT_FALSE(decode(encode({Op::FMADD, 4, 5, 6, 7, 0}) | 1u << 31));
  EXPECT_THROW(encode({Op::ADDI, 4, 4, 0, 0, 8192}), std::invalid_argument);
  EXPECT_THROW(encode({Op::ADD, 64, 4, 0, 0, 0}), std::invalid_argument);
  EXPECT_EQ(opByMnemonic("fcvt.s.w"), Op::FCVT_S_W);
  EXPECT_FALSE(opByMnemonic("nosuch"));
}

} // namespace
} // namespace trax::isa
