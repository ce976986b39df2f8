// Every instruction's semantics, edge cases included, run through the whole
// simulator (builder -> ELF -> loader -> decoder -> interpreter).
#include "TestUtil.h"

#include <bit>
#include <climits>
#include <cmath>
#include <gtest/gtest.h>
#include <set>

namespace trax::sim {
namespace {

using isa::Op;
using namespace reg;
using test::runProgram;

uint32_t f2u(float f) { return std::bit_cast<uint32_t>(f); }
constexpr uint32_t QNaN = 0x7fc00000u, PInf = 0x7f800000u, NInf = 0xff800000u,
                   NZero = 0x80000000u;
constexpr uint32_t MinDenorm = 0x00000001u, MaxDenorm = 0x007fffffu,
                   MinNormal = 0x00800000u;
constexpr uint32_t SNaN = 0x7fa00001u, NegNaNPayload = 0xffc12345u;

// Ops checked in this file, declared next to the test that checks them (ctest
// runs every test in its own process, so the list cannot be collected at run
// time); the last test fails if a table op is checked nowhere.
std::set<Op> &covered() {
  static std::set<Op> s;
  return s;
}
bool covers(std::initializer_list<Op> ops) {
  covered().insert(ops.begin(), ops.end());
  return true;
}
#define TRAX_COVERS(NAME, ...)                                                 \
  [[maybe_unused]] const bool covers##NAME = covers({__VA_ARGS__});

uint32_t exec(Op op, uint32_t a, uint32_t b = 0, uint32_t c = 0,
              ChipConfig chip = test::smallChip()) {
  covered().insert(op);
  ProgramBuilder p;
  p.li(a0, a);
  p.li(a1, b);
  p.li(a2, c);
  const isa::InsnInfo &info = isa::info(op);
  if (info.format == isa::Format::R4)
    p.r4(op, a3, a0, a1, a2);
  else if (info.fields & isa::FieldRs2)
    p.r(op, a3, a0, a1);
  else
    p.r(op, a3, a0);
  p.halt();
  auto r = runProgram(p, chip);
  EXPECT_FALSE(r.result.fault) << r.result.fault->message;
  return r.reg(a3);
}

uint32_t execImm(Op op, uint32_t a, int32_t imm) {
  covered().insert(op);
  ProgramBuilder p;
  p.li(a0, a);
  p.i(op, a3, a0, imm);
  p.halt();
  auto r = runProgram(p);
  EXPECT_FALSE(r.result.fault);
  return r.reg(a3);
}

TRAX_COVERS(IntegerAluWrapsAndShiftsUseLowFiveBits, Op::ADD, Op::SUB, Op::AND,
            Op::OR, Op::XOR, Op::SLL, Op::SRL, Op::SRA, Op::SLT, Op::SLTU)
TEST(Semantics, IntegerAluWrapsAndShiftsUseLowFiveBits) {
  EXPECT_EQ(exec(Op::ADD, 0x7fffffffu, 1), 0x80000000u);
  EXPECT_EQ(exec(Op::ADD, 0xffffffffu, 1), 0u);
  EXPECT_EQ(exec(Op::SUB, 0x80000000u, 1), 0x7fffffffu);
  EXPECT_EQ(exec(Op::SUB, 0, 1), 0xffffffffu);
  EXPECT_EQ(exec(Op::AND, 0xf0f0f0f0u, 0xff00ff00u), 0xf000f000u);
  EXPECT_EQ(exec(Op::OR, 0xf0f0f0f0u, 0x0f000000u), 0xfff0f0f0u);
  EXPECT_EQ(exec(Op::XOR, 0xffffffffu, 0x12345678u), 0xedcba987u);
  EXPECT_EQ(exec(Op::SLL, 1, 31), 0x80000000u);
  EXPECT_EQ(exec(Op::SLL, 1, 32), 1u);
  EXPECT_EQ(exec(Op::SLL, 1, 33), 2u);
  EXPECT_EQ(exec(Op::SRL, 0x80000000u, 31), 1u);
  EXPECT_EQ(exec(Op::SRL, 0x80000000u, 32), 0x80000000u);
  EXPECT_EQ(exec(Op::SRL, 0x80000000u, 0xffffffe1u), 0x40000000u);
  EXPECT_EQ(exec(Op::SRA, 0x80000000u, 31), 0xffffffffu);
  EXPECT_EQ(exec(Op::SRA, 0x80000000u, 64), 0x80000000u);
  EXPECT_EQ(exec(Op::SRA, 0x40000000u, 30), 1u);
  EXPECT_EQ(exec(Op::SLT, 0xffffffffu, 0), 1u);
  EXPECT_EQ(exec(Op::SLT, 0, 0xffffffffu), 0u);
  EXPECT_EQ(exec(Op::SLT, 0x80000000u, 0x7fffffffu), 1u);
  EXPECT_EQ(exec(Op::SLTU, 0xffffffffu, 0), 0u);
  EXPECT_EQ(exec(Op::SLTU, 0, 0xffffffffu), 1u);
  EXPECT_EQ(exec(Op::SLTU, 5, 5), 0u);
}

TRAX_COVERS(ImmediateForms, Op::ADDI, Op::ANDI, Op::ORI, Op::XORI, Op::SLTI,
            Op::SLTIU, Op::SLLI, Op::SRLI, Op::SRAI, Op::LUI)
TEST(Semantics, ImmediateForms) {
  EXPECT_EQ(execImm(Op::ADDI, 5, -6), 0xffffffffu);
  EXPECT_EQ(execImm(Op::ADDI, 0x7fffffffu, 1), 0x80000000u);
  EXPECT_EQ(execImm(Op::ANDI, 0xffffffffu, -8192), 0xffffe000u);
  EXPECT_EQ(execImm(Op::ORI, 0, -1), 0xffffffffu);
  EXPECT_EQ(execImm(Op::XORI, 0xffffffffu, 0xff), 0xffffff00u);
  EXPECT_EQ(execImm(Op::SLTI, 0xfffffffeu, -1), 1u);
  EXPECT_EQ(execImm(Op::SLTI, 3, 3), 0u);
  EXPECT_EQ(execImm(Op::SLTIU, 5, -1), 1u); // -1 compares as 0xffffffff
  EXPECT_EQ(execImm(Op::SLTIU, 0xffffffffu, -1), 0u);
  EXPECT_EQ(execImm(Op::SLLI, 3, 31), 0x80000000u);
  EXPECT_EQ(execImm(Op::SRLI, 0xffffffffu, 31), 1u);
  EXPECT_EQ(execImm(Op::SRAI, 0x80000000u, 4), 0xf8000000u);
  EXPECT_EQ(execImm(Op::SRAI, 7, 0), 7u);
  covered().insert(Op::LUI);
  ProgramBuilder p;
  p.emit(Op::LUI, a3, 0, 0, 0xfffff);
  p.emit(Op::LUI, a4, 0, 0, 1);
  p.i(Op::ADDI, zero, zero, 77); // writes to r0 are discarded
  p.r(Op::ADD, a5, zero, zero);
  p.halt();
  auto r = runProgram(p);
  EXPECT_EQ(r.reg(a3), 0xfffff000u);
  EXPECT_EQ(r.reg(a4), 0x1000u);
  EXPECT_EQ(r.reg(a5), 0u);
}

TRAX_COVERS(MultiplyAndDivide, Op::MUL, Op::MULH, Op::MULHU, Op::DIV, Op::DIVU,
            Op::REM, Op::REMU)
TEST(Semantics, MultiplyAndDivide) {
  EXPECT_EQ(exec(Op::MUL, 0x10000u, 0x10000u), 0u);
  EXPECT_EQ(exec(Op::MUL, 0xffffffffu, 0xffffffffu), 1u);
  EXPECT_EQ(exec(Op::MULH, 0xffffffffu, 0xffffffffu), 0u);
  EXPECT_EQ(exec(Op::MULH, 0x80000000u, 0x80000000u), 0x40000000u);
  EXPECT_EQ(exec(Op::MULH, 0x80000000u, 1), 0xffffffffu);
  EXPECT_EQ(exec(Op::MULHU, 0xffffffffu, 0xffffffffu), 0xfffffffeu);
  EXPECT_EQ(exec(Op::MULHU, 0x80000000u, 2), 1u);
  EXPECT_EQ(exec(Op::DIV, uint32_t(-7), 2), uint32_t(-3));
  EXPECT_EQ(exec(Op::DIV, 0x80000000u, 0xffffffffu),
            0x80000000u); // INT_MIN / -1
  EXPECT_EQ(exec(Op::DIV, 7, 0xffffffffu), uint32_t(-7));
  EXPECT_EQ(exec(Op::DIVU, 0xffffffffu, 2), 0x7fffffffu);
  EXPECT_EQ(exec(Op::DIVU, 0x80000000u, 0xffffffffu), 0u);
  EXPECT_EQ(exec(Op::REM, uint32_t(-7), 2), uint32_t(-1));
  EXPECT_EQ(exec(Op::REM, 7, uint32_t(-2)), 1u);
  EXPECT_EQ(exec(Op::REM, 0x80000000u, 0xffffffffu), 0u); // INT_MIN % -1
  EXPECT_EQ(exec(Op::REMU, 0xffffffffu, 10), 5u);
}

TEST(Semantics, DivisionByZeroFaults) {
  for (Op op : {Op::DIV, Op::DIVU, Op::REM, Op::REMU}) {
    ProgramBuilder p;
    p.li(a0, 1);
    p.r(op, a3, a0, zero);
    p.halt();
    auto r = runProgram(p);
    ASSERT_TRUE(r.result.fault);
    EXPECT_EQ(r.result.fault->kind, FaultKind::DivisionByZero);
    EXPECT_NE(r.result.fault->message.find("zero"), std::string::npos);
  }
}

TRAX_COVERS(FloatArithmeticIeee, Op::FADD, Op::FSUB, Op::FMUL)
TEST(Semantics, FloatArithmeticIeee) {
  EXPECT_EQ(exec(Op::FADD, f2u(1.5f), f2u(2.25f)), f2u(3.75f));
  EXPECT_EQ(exec(Op::FADD, f2u(1.0f), f2u(0x1p-24f)), f2u(1.0f)); // tie to even
  EXPECT_EQ(exec(Op::FADD, f2u(1.0f), f2u(0x1.8p-24f)), f2u(1.0f + 0x1p-23f));
  EXPECT_EQ(exec(Op::FADD, PInf, NInf), QNaN);
  EXPECT_EQ(exec(Op::FADD, NZero, NZero), NZero);
  EXPECT_EQ(exec(Op::FADD, NZero, 0), 0u);
  EXPECT_EQ(exec(Op::FADD, SNaN, f2u(1.0f)), QNaN); // canonical NaN
  EXPECT_EQ(exec(Op::FADD, NegNaNPayload, f2u(1.0f)), QNaN);
  EXPECT_EQ(exec(Op::FADD, MinDenorm, MinDenorm), 2u); // denormals are kept
  EXPECT_EQ(exec(Op::FADD, MaxDenorm, MinDenorm), MinNormal);
  EXPECT_EQ(exec(Op::FSUB, f2u(1.0f), f2u(1.0f)), 0u);
  EXPECT_EQ(exec(Op::FSUB, PInf, PInf), QNaN);
  EXPECT_EQ(exec(Op::FSUB, MinNormal, MinDenorm), MaxDenorm);
  EXPECT_EQ(exec(Op::FMUL, f2u(0x1p-126f), f2u(0.5f)), 0x00400000u);
  EXPECT_EQ(exec(Op::FMUL, PInf, 0), QNaN);
  EXPECT_EQ(exec(Op::FMUL, f2u(-2.0f), 0), NZero);
  EXPECT_EQ(exec(Op::FMUL, f2u(0x1p100f), f2u(0x1p100f)), PInf);
  EXPECT_EQ(exec(Op::FMUL, f2u(3.0f), f2u(1.0f / 3.0f)),
            f2u(3.0f * (1.0f / 3.0f)));
}

TRAX_COVERS(FloatMinMaxSignCompare, Op::FMIN, Op::FMAX, Op::FSGNJ, Op::FABS,
            Op::FNEG, Op::FEQ, Op::FLT, Op::FLE)
TEST(Semantics, FloatMinMaxSignCompare) {
  EXPECT_EQ(exec(Op::FMIN, f2u(1.0f), f2u(-1.0f)), f2u(-1.0f));
  EXPECT_EQ(exec(Op::FMIN, 0, NZero), NZero);
  EXPECT_EQ(exec(Op::FMIN, NZero, 0), NZero);
  EXPECT_EQ(exec(Op::FMIN, QNaN, f2u(2.0f)), f2u(2.0f));
  EXPECT_EQ(exec(Op::FMIN, f2u(2.0f), NegNaNPayload), f2u(2.0f));
  EXPECT_EQ(exec(Op::FMIN, QNaN, SNaN), QNaN);
  EXPECT_EQ(exec(Op::FMIN, NInf, f2u(-1e30f)), NInf);
  EXPECT_EQ(exec(Op::FMAX, 0, NZero), 0u);
  EXPECT_EQ(exec(Op::FMAX, NZero, 0), 0u);
  EXPECT_EQ(exec(Op::FMAX, QNaN, f2u(-2.0f)), f2u(-2.0f));
  EXPECT_EQ(exec(Op::FMAX, MinDenorm, 0), MinDenorm);
  EXPECT_EQ(exec(Op::FSGNJ, f2u(3.0f), NZero), f2u(-3.0f));
  EXPECT_EQ(exec(Op::FSGNJ, NegNaNPayload, 0), 0x7fc12345u);
  EXPECT_EQ(exec(Op::FABS, NegNaNPayload),
            0x7fc12345u); // NaN kept, sign cleared
  EXPECT_EQ(exec(Op::FABS, NZero), 0u);
  EXPECT_EQ(exec(Op::FNEG, 0), NZero);
  EXPECT_EQ(exec(Op::FNEG, SNaN), SNaN | 0x80000000u);
  EXPECT_EQ(exec(Op::FEQ, 0, NZero), 1u);
  EXPECT_EQ(exec(Op::FEQ, QNaN, QNaN), 0u);
  EXPECT_EQ(exec(Op::FLT, NZero, 0), 0u);
  EXPECT_EQ(exec(Op::FLT, NInf, MinDenorm), 1u);
  EXPECT_EQ(exec(Op::FLT, QNaN, PInf), 0u);
  EXPECT_EQ(exec(Op::FLE, 0, NZero), 1u);
  EXPECT_EQ(exec(Op::FLE, PInf, QNaN), 0u);
}

TRAX_COVERS(Conversions, Op::FCVT_S_W, Op::FCVT_S_WU, Op::FCVT_W_S,
            Op::FCVT_WU_S)
TEST(Semantics, Conversions) {
  EXPECT_EQ(exec(Op::FCVT_S_W, 0xffffffffu), f2u(-1.0f));
  EXPECT_EQ(exec(Op::FCVT_S_W, 0x80000000u), f2u(-2147483648.0f));
  EXPECT_EQ(exec(Op::FCVT_S_W, 16777217u), f2u(16777216.0f)); // ties to even
  EXPECT_EQ(exec(Op::FCVT_S_W, 16777219u), f2u(16777220.0f));
  EXPECT_EQ(exec(Op::FCVT_S_WU, 0xffffffffu), f2u(4294967296.0f));
  EXPECT_EQ(exec(Op::FCVT_S_WU, 0x80000000u), f2u(2147483648.0f));
  EXPECT_EQ(exec(Op::FCVT_W_S, f2u(-1.9f)), uint32_t(-1));
  EXPECT_EQ(exec(Op::FCVT_W_S, f2u(2.9f)), 2u);
  EXPECT_EQ(exec(Op::FCVT_W_S, f2u(3e9f)), 0x7fffffffu);
  EXPECT_EQ(exec(Op::FCVT_W_S, f2u(-3e9f)), 0x80000000u);
  EXPECT_EQ(exec(Op::FCVT_W_S, NInf), 0x80000000u);
  EXPECT_EQ(exec(Op::FCVT_W_S, QNaN), 0u);
  EXPECT_EQ(exec(Op::FCVT_W_S, f2u(-2147483648.0f)), 0x80000000u);
  EXPECT_EQ(exec(Op::FCVT_WU_S, f2u(-0.5f)), 0u);
  EXPECT_EQ(exec(Op::FCVT_WU_S, f2u(-5.0f)), 0u);
  EXPECT_EQ(exec(Op::FCVT_WU_S, f2u(4294967040.0f)), 4294967040u);
  EXPECT_EQ(exec(Op::FCVT_WU_S, f2u(5e9f)), 0xffffffffu);
  EXPECT_EQ(exec(Op::FCVT_WU_S, PInf), 0xffffffffu);
  EXPECT_EQ(exec(Op::FCVT_WU_S, NegNaNPayload), 0u);
}

TRAX_COVERS(SpecialFunctionEdges, Op::FDIV, Op::FRCP, Op::FSQRT, Op::FRSQRT,
            Op::FRCPA, Op::FRSQRTA, Op::FDIVA)
TEST(Semantics, SpecialFunctionEdges) {
  EXPECT_EQ(exec(Op::FDIV, f2u(1.0f), f2u(3.0f)), f2u(1.0f / 3.0f));
  EXPECT_EQ(exec(Op::FDIV, f2u(1.0f), 0), PInf);
  EXPECT_EQ(exec(Op::FDIV, f2u(1.0f), NZero), NInf);
  EXPECT_EQ(exec(Op::FDIV, 0, 0), QNaN);
  EXPECT_EQ(exec(Op::FDIV, PInf, PInf), QNaN);
  EXPECT_EQ(exec(Op::FDIV, MinNormal, f2u(4.0f)), 0x00200000u);
  EXPECT_EQ(exec(Op::FRCP, NZero), NInf);
  EXPECT_EQ(exec(Op::FRCP, PInf), 0u);
  EXPECT_EQ(exec(Op::FRCP, MinDenorm), PInf);
  EXPECT_EQ(exec(Op::FRCP, f2u(4.0f)), f2u(0.25f));
  EXPECT_EQ(exec(Op::FSQRT, f2u(-1.0f)), QNaN);
  EXPECT_EQ(exec(Op::FSQRT, NZero), NZero);
  EXPECT_EQ(exec(Op::FSQRT, PInf), PInf);
  EXPECT_EQ(exec(Op::FSQRT, f2u(2.0f)), f2u(std::sqrt(2.0f)));
  EXPECT_EQ(exec(Op::FSQRT, MinDenorm),
            f2u(static_cast<float>(std::sqrt(2.0) * 0x1p-75)));
  EXPECT_EQ(exec(Op::FRSQRT, f2u(4.0f)), f2u(0.5f));
  EXPECT_EQ(exec(Op::FRSQRT, 0), PInf);
  EXPECT_EQ(exec(Op::FRSQRT, NZero), NInf);
  EXPECT_EQ(exec(Op::FRSQRT, PInf), 0u);
  EXPECT_EQ(exec(Op::FRSQRT, f2u(-4.0f)), QNaN);
  EXPECT_EQ(exec(Op::FRSQRT, QNaN), QNaN);
  EXPECT_EQ(exec(Op::FRSQRT, MinDenorm),
            f2u(static_cast<float>(std::sqrt(2.0) * 0x1p74)));
  EXPECT_EQ(exec(Op::FRCPA, NZero), NInf);
  EXPECT_EQ(exec(Op::FRCPA, PInf), 0u);
  EXPECT_EQ(exec(Op::FRCPA, NegNaNPayload), QNaN);
  EXPECT_NEAR(std::bit_cast<float>(exec(Op::FRCPA, f2u(2.0f))), 0.5f, 1e-5f);
  EXPECT_EQ(exec(Op::FRSQRTA, f2u(-1.0f)), QNaN);
  EXPECT_EQ(exec(Op::FRSQRTA, 0), PInf);
  EXPECT_EQ(exec(Op::FRSQRTA, PInf), 0u);
  EXPECT_NEAR(std::bit_cast<float>(exec(Op::FRSQRTA, f2u(4.0f))), 0.5f, 1e-5f);
  EXPECT_EQ(exec(Op::FDIVA, 0, 0), QNaN);
  EXPECT_NEAR(std::bit_cast<float>(exec(Op::FDIVA, f2u(1.0f), f2u(3.0f))),
              1.0f / 3.0f, 1e-5f);
}

TRAX_COVERS(FusedMultiplyAddNeedsTheFeature, Op::FMADD, Op::FMSUB, Op::FNMADD,
            Op::FNMSUB)
TEST(Semantics, FusedMultiplyAddNeedsTheFeature) {
  ChipConfig fma = test::smallChip();
  fma.fma = true;
  float a = 1.0f + 0x1p-12f, b = 1.0f - 0x1p-12f; // a*b = 1 - 2^-24 exactly
  EXPECT_EQ(exec(Op::FMADD, f2u(a), f2u(b), f2u(-1.0f), fma),
            f2u(-0x1p-24f)); // one rounding
  EXPECT_EQ(exec(Op::FMSUB, f2u(a), f2u(b), f2u(1.0f), fma), f2u(-0x1p-24f));
  EXPECT_EQ(exec(Op::FNMADD, f2u(a), f2u(b), f2u(-1.0f), fma), f2u(0x1p-24f));
  EXPECT_EQ(exec(Op::FNMSUB, f2u(a), f2u(b), f2u(1.0f), fma), f2u(0x1p-24f));
  EXPECT_EQ(exec(Op::FMADD, PInf, 0, f2u(1.0f), fma), QNaN);
  // Without --fma the instruction is refused when executed.
  ProgramBuilder p;
  p.r4(Op::FMADD, a3, a0, a1, a2);
  p.halt();
  auto r = runProgram(p);
  ASSERT_TRUE(r.result.fault);
  EXPECT_EQ(r.result.fault->kind, FaultKind::MissingFeature);
  EXPECT_NE(r.result.fault->message.find("fmadd"), std::string::npos);
}

TRAX_COVERS(LocalLoadsAndStores, Op::LB, Op::LBU, Op::LH, Op::LHU, Op::LW,
            Op::SB, Op::SH, Op::SW)
TEST(Semantics, LocalLoadsAndStores) {
  for (Op op :
       {Op::LB, Op::LBU, Op::LH, Op::LHU, Op::LW, Op::SB, Op::SH, Op::SW})
    covered().insert(op);
  ProgramBuilder p;
  uint32_t buf = p.dataWords(std::vector<uint32_t>{0x8081f2f3u, 0});
  p.li(a0, buf);
  p.i(Op::LB, a1, a0, 0);
  p.i(Op::LBU, a2, a0, 0);
  p.i(Op::LH, a3, a0, 2);
  p.i(Op::LHU, a4, a0, 2);
  p.i(Op::LW, a5, a0, 0);
  p.li(t(0), 0xdeadbeefu);
  p.store(Op::SW, t(0), a0, 4);
  p.store(Op::SB, zero, a0, 4);
  p.store(Op::SH, a2, a0, 6); // 0x00f3 into the high half
  p.i(Op::LW, a6, a0, 4);
  p.halt();
  auto r = runProgram(p);
  ASSERT_FALSE(r.result.fault);
  EXPECT_EQ(r.reg(a1), 0xfffffff3u);
  EXPECT_EQ(r.reg(a2), 0xf3u);
  EXPECT_EQ(r.reg(a3), 0xffff8081u);
  EXPECT_EQ(r.reg(a4), 0x8081u);
  EXPECT_EQ(r.reg(a5), 0x8081f2f3u);
  EXPECT_EQ(r.reg(a6), 0x00f3be00u);
}

TRAX_COVERS(GlobalMemoryAndHeader, Op::LDG, Op::STG)
TEST(Semantics, GlobalMemoryAndHeader) {
  covered().insert(Op::LDG);
  covered().insert(Op::STG);
  ProgramBuilder p;
  p.i(Op::LDG, a0, zero, TRAX_XRES);
  p.i(Op::LDG, a1, zero, TRAX_START_FB);
  p.li(t(0), 0x12345678u);
  p.store(Op::STG, t(0), a1, 5);
  p.i(Op::LDG, a2, a1, 5);
  p.i(Op::LDG, a3, zero, TRAX_F_YRES);
  p.halt();
  auto r = runProgram(p, test::smallChip(), 8, 2);
  ASSERT_FALSE(r.result.fault);
  EXPECT_EQ(r.reg(a0), 8u);
  EXPECT_EQ(r.reg(a2), 0x12345678u);
  EXPECT_EQ(r.reg(a3), f2u(2.0f));
  EXPECT_EQ(r.machine->readGlobal(r.reg(a1) + 5), 0x12345678u);
}

TRAX_COVERS(BranchesAndJumps, Op::BEQ, Op::BNE, Op::BLT, Op::BGE, Op::BLTU,
            Op::BGEU, Op::JAL, Op::JALR)
TEST(Semantics, BranchesAndJumps) {
  for (Op op : {Op::BEQ, Op::BNE, Op::BLT, Op::BGE, Op::BLTU, Op::BGEU, Op::JAL,
                Op::JALR})
    covered().insert(op);
  // Each branch adds its bit to a5 when taken: expect exactly the taken set.
  ProgramBuilder p;
  p.li(a0, 0xffffffffu); // -1 / UINT_MAX
  p.li(a1, 1);
  struct Case {
    Op op;
    unsigned x, y;
    bool taken;
  } cases[] = {{Op::BEQ, a0, a0, true},   {Op::BEQ, a0, a1, false},
               {Op::BNE, a0, a1, true},   {Op::BLT, a0, a1, true},
               {Op::BLT, a1, a0, false},  {Op::BGE, a1, a0, true},
               {Op::BGE, a1, a1, true},   {Op::BLTU, a1, a0, true},
               {Op::BLTU, a0, a1, false}, {Op::BGEU, a0, a1, true},
               {Op::BGEU, a1, a0, false}};
  uint32_t expected = 0;
  for (unsigned k = 0; k < std::size(cases); ++k) {
    auto skip = p.newLabel();
    auto hit = p.newLabel();
    p.branch(cases[k].op, cases[k].x, cases[k].y, hit);
    p.jal(zero, skip);
    p.bind(hit);
    p.i(Op::ORI, a5, a5, 1 << k);
    p.bind(skip);
    expected |= cases[k].taken << k;
  }
  // A backward loop, a call through jal/jalr and a return.
  auto loop = p.newLabel(), fn = p.newLabel(), after = p.newLabel();
  p.li(t(0), 10);
  p.bind(loop);
  p.i(Op::ADDI, t(1), t(1), 3);
  p.i(Op::ADDI, t(0), t(0), -1);
  p.branch(Op::BNE, t(0), zero, loop);
  p.jal(ra, fn);
  p.jal(zero, after);
  p.bind(fn);
  p.i(Op::ADDI, t(2), zero, 42);
  p.i(Op::JALR, zero, ra, 0);
  p.bind(after);
  p.halt();
  auto r = runProgram(p);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.reg(a5), expected);
  EXPECT_EQ(r.reg(t(1)), 30u);
  EXPECT_EQ(r.reg(t(2)), 42u);
  EXPECT_NE(r.reg(ra), 0u);
}

TRAX_COVERS(ThreadInformationRandAndClock, Op::THREADID, Op::COREID, Op::L2ID,
            Op::RAND, Op::CLOCK)
TEST(Semantics, ThreadInformationRandAndClock) {
  for (Op op : {Op::THREADID, Op::COREID, Op::L2ID, Op::RAND, Op::CLOCK})
    covered().insert(op);
  ProgramBuilder p;
  p.r(Op::THREADID, a0, 0);
  p.r(Op::COREID, a1, 0);
  p.r(Op::L2ID, a2, 0);
  p.r(Op::RAND, a3, 0);
  p.r(Op::RAND, a4, 0);
  p.r(Op::CLOCK, a5, 0);
  p.halt();
  ChipConfig chip = test::smallChip(4, 3);
  chip.numL2s = 2;
  auto r = runProgram(p, chip);
  ASSERT_FALSE(r.result.fault);
  for (uint32_t k = 0; k < 12; ++k) {
    EXPECT_EQ(r.reg(a0, k), k);
    EXPECT_EQ(r.reg(a1, k), k / 3);
    EXPECT_EQ(r.reg(a2, k), k / 3 / 2);
    float x = std::bit_cast<float>(r.reg(a3, k)),
          y = std::bit_cast<float>(r.reg(a4, k));
    EXPECT_GE(x, 0.0f);
    EXPECT_LT(x, 1.0f);
    EXPECT_NE(x, y);
    EXPECT_EQ(r.reg(a5, k), 5u); // five instructions before it
  }
  EXPECT_NE(r.reg(a3, 0), r.reg(a3, 1));
  // Same seed, same sequence; other seed, other sequence.
  auto again = runProgram(p, chip);
  EXPECT_EQ(again.reg(a3, 7), r.reg(a3, 7));
  chip.seed = 99;
  auto seeded = runProgram(p, chip);
  EXPECT_NE(seeded.reg(a3, 7), r.reg(a3, 7));
}

TRAX_COVERS(Printing, Op::PRINTI, Op::PRINTF, Op::PRINT, Op::HALT)
TEST(Semantics, Printing) {
  for (Op op : {Op::PRINTI, Op::PRINTF, Op::PRINT, Op::HALT})
    covered().insert(op);
  ProgramBuilder p;
  uint32_t fmt = p.string("x=%d f=%.2f s=%s c=%c|%5u|\n");
  uint32_t str = p.string("hi");
  uint32_t args =
      p.dataWords(std::vector<uint32_t>{uint32_t(-3), f2u(2.5f), 0, 'Z', 42});
  p.li(t(0), str);
  p.li(t(1), args);
  p.store(Op::SW, t(0), t(1), 8);
  p.li(a0, uint32_t(-12));
  p.r(Op::PRINTI, 0, a0);
  p.lf(a0, 0.1f);
  p.r(Op::PRINTF, 0, a0);
  p.li(a0, fmt);
  p.r(Op::PRINT, 0, a0, t(1));
  p.halt();
  auto r = runProgram(p);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.output, "-12\n0.1\nx=-3 f=2.50 s=hi c=Z|   42|\n");
}

// Runs last in this file (gtest keeps declaration order within a file).
TEST(Semantics, ZZEveryTableInstructionIsChecked) {
  std::set<Op> elsewhere = {Op::GINC,  Op::GDEC, Op::GADD,    Op::GINCRESET,
                            Op::GREAD, Op::GSET, Op::BARRIER, Op::SEMACQ,
                            Op::SEMREL}; // SyncTest.cpp
  for (unsigned k = 0; k < isa::NumOps; ++k) {
    Op op = static_cast<Op>(k);
    EXPECT_TRUE(covered().count(op) || elsewhere.count(op))
        << isa::info(op).mnemonic << " has no semantics test";
  }
}

} // namespace
} // namespace trax::sim
