// Every kind of fault stops the run with a report naming thread, pc,
// instruction, address.
#include "TestUtil.h"

#include <gtest/gtest.h>

namespace trax::sim {
namespace {

using isa::Op;
using namespace reg;
using test::runProgram;

FaultReport expectFault(const ProgramBuilder &p, FaultKind kind,
                        ChipConfig chip = test::smallChip()) {
  auto r = runProgram(p, chip);
  EXPECT_TRUE(r.result.fault);
  if (!r.result.fault)
    return {};
  EXPECT_EQ(r.result.fault->kind, kind) << r.result.fault->message;
  EXPECT_NE(r.result.fault->message.find("thread"), std::string::npos);
  EXPECT_NE(r.result.fault->message.find("pc 0x"), std::string::npos);
  return *r.result.fault;
}

TEST(Fault, IllegalInstruction) {
  ProgramBuilder p;
  p.li(a0, 1);
  p.word(0); // the all-zero word is never an instruction
  auto f = expectFault(p, FaultKind::IllegalInstruction);
  EXPECT_EQ(f.pc, ProgramBuilder::TextBase + 4);
  EXPECT_NE(f.message.find(".word 0x00000000"), std::string::npos) << f.message;
  ProgramBuilder q;
  q.word(0x00000001u | 0x7fu << 24); // R family, unknown funct
  expectFault(q, FaultKind::IllegalInstruction);
}

TEST(Fault, NonZeroUnusedFieldIsIllegal) {
  ProgramBuilder p;
  uint32_t halt = isa::encode({isa::Op::HALT});
  p.word(halt | 1u << 6); // rd field set on an R0 instruction
  expectFault(p, FaultKind::IllegalInstruction);
}

TEST(Fault, LocalOutOfRangeAndMisaligned) {
  ProgramBuilder p;
  p.i(Op::LW, a0, zero, 16); // null-page access
  auto f = expectFault(p, FaultKind::LocalOutOfRange);
  EXPECT_EQ(f.address, 16u);
  EXPECT_NE(f.message.find("lw a0, 16(zero)"), std::string::npos) << f.message;
  ProgramBuilder q;
  q.li(a0, 65536 - 2);
  q.store(Op::SW, a0, a0, 0); // crosses the end of the store
  expectFault(q, FaultKind::LocalOutOfRange);
  ProgramBuilder m;
  m.li(a0, 258);
  m.i(Op::LW, a1, a0, 0);
  auto g = expectFault(m, FaultKind::LocalMisaligned);
  EXPECT_EQ(g.address, 258u);
  ProgramBuilder h;
  h.li(a0, 257);
  h.i(Op::LH, a1, a0, 0);
  expectFault(h, FaultKind::LocalMisaligned);
}

TEST(Fault, GlobalOutOfRange) {
  ProgramBuilder p;
  p.li(a0, 1 << 16); // smallChip has 2^16 words
  p.i(Op::LDG, a1, a0, 0);
  auto f = expectFault(p, FaultKind::GlobalOutOfRange);
  EXPECT_EQ(f.address, 1u << 16);
  ProgramBuilder q;
  q.li(a0, 0xffffffffu);
  q.store(Op::STG, a0, a0, 0);
  expectFault(q, FaultKind::GlobalOutOfRange);
}

TEST(Fault, StackOverflowPastTheData) {
  ProgramBuilder p;
  p.bss(1024);
  auto loop = p.newLabel();
  p.bind(loop); // recursion without end: sp walks down into the data
  p.i(Op::ADDI, sp, sp, -16);
  p.store(Op::SW, ra, sp, 0);
  p.jal(zero, loop);
  auto f = expectFault(p, FaultKind::StackOverflow);
  EXPECT_NE(f.message.find("stack overflow"), std::string::npos);
  EXPECT_LT(f.address, 256u + 1024u);
}

TEST(Fault, JumpOutsideText) {
  ProgramBuilder p;
  p.li(a0, 0x40);
  p.i(Op::JALR, ra, a0, 0);
  auto f = expectFault(p, FaultKind::JumpOutsideText);
  EXPECT_EQ(f.address, 0x40u);
  ProgramBuilder q;
  q.li(a0, ProgramBuilder::TextBase + 2); // misaligned target inside .text
  q.i(Op::JALR, ra, a0, 0);
  q.halt();
  expectFault(q, FaultKind::JumpOutsideText);
  ProgramBuilder r; // a branch whose target is outside, taken
  r.li(a0, 1);
  r.word(isa::encode({isa::Op::BNE, 0, 4, 0, 0, 100}));
  r.halt();
  auto g = expectFault(r, FaultKind::JumpOutsideText);
  EXPECT_EQ(g.pc, ProgramBuilder::TextBase + 4);
  EXPECT_EQ(g.address, ProgramBuilder::TextBase + 4 + 400);
  ProgramBuilder s; // not taken: no fault
  s.word(isa::encode({isa::Op::BNE, 0, 0, 0, 0, 100}));
  s.halt();
  EXPECT_FALSE(runProgram(s).result.fault);
  ProgramBuilder e; // running off the end of .text
  e.li(a0, 1);
  expectFault(e, FaultKind::JumpOutsideText);
}

TEST(Fault, BarrierDeadlockWhenSomeThreadsHalted) {
  ProgramBuilder p;
  p.r(Op::THREADID, a0, 0);
  auto end = p.newLabel();
  p.branch(Op::BEQ, a0, zero, end); // thread 0 halts at once
  p.op0(Op::BARRIER);
  p.bind(end);
  p.halt();
  auto f = expectFault(p, FaultKind::Deadlock, test::smallChip(1, 4));
  EXPECT_EQ(f.thread, 1u);
  EXPECT_NE(f.message.find("barrier"), std::string::npos) << f.message;
}

TEST(Fault, SemaphoreErrors) {
  ProgramBuilder p;
  p.r(Op::SEMREL, 0, zero); // not held
  p.halt();
  expectFault(p, FaultKind::SemaphoreNotHeld);
  ProgramBuilder q;
  q.li(a0, 8); // --num-globals 8: registers 0..7
  q.r(Op::GINC, a1, a0);
  q.halt();
  expectFault(q, FaultKind::BadGlobalRegister);
  ProgramBuilder d; // every thread acquires, nobody releases
  d.r(Op::SEMACQ, 0, zero);
  d.r(Op::SEMACQ, 0, zero);
  d.halt();
  expectFault(d, FaultKind::Deadlock, test::smallChip(1, 2));
}

TEST(Fault, InstructionLimit) {
  ProgramBuilder p;
  auto loop = p.newLabel();
  p.bind(loop);
  p.jal(zero, loop);
  ChipConfig chip = test::smallChip(1, 2);
  chip.maxInstructions = 1000;
  chip.quantum = 300;
  auto f = expectFault(p, FaultKind::InstructionLimit, chip);
  EXPECT_EQ(f.thread, 0u);
  EXPECT_NE(f.message.find("1000"), std::string::npos) << f.message;
}

TEST(Fault, PrintWithBadFormat) {
  ProgramBuilder p;
  uint32_t fmt = p.string("%q");
  p.li(a0, fmt);
  p.li(a1, fmt);
  p.r(Op::PRINT, 0, a0, a1);
  p.halt();
  auto f = expectFault(p, FaultKind::PrintError);
  EXPECT_NE(f.message.find("unknown conversion"), std::string::npos)
      << f.message;
  ProgramBuilder q;
  q.r(Op::PRINT, 0, zero, zero); // format at address 0
  expectFault(q, FaultKind::LocalOutOfRange);
}

TEST(Fault, LowestThreadIdOfTheRoundIsReported) {
  ProgramBuilder p;
  p.r(Op::THREADID, a0, 0);
  p.li(t(0), 2);
  auto bad = p.newLabel();
  p.branch(Op::BGE, a0, t(0), bad); // threads 2.. fault
  p.halt();
  p.bind(bad);
  p.i(Op::LW, a1, zero, 0);
  for (unsigned h : {1u, 2u}) {
    ChipConfig chip = test::smallChip(2, 8);
    chip.hostThreads = h;
    auto f = expectFault(p, FaultKind::LocalOutOfRange, chip);
    EXPECT_EQ(f.thread, 2u);
  }
}

TEST(Fault, ConfigurationErrors) {
  ProgramBuilder p;
  p.halt();
  p.setFlags(EF_TRAX_FMA);
  MemoryImage image;
  addFrameBuffer(image, 4, 4, 1);
  finishImage(image, 1 << 16);
  ChipConfig chip = test::smallChip();
  EXPECT_THROW(Machine(p.program(), chip, image),
               ConfigError); // fma program, no --fma
  chip.fma = true;
  EXPECT_NO_THROW(Machine(p.program(), chip, image));
  chip.localStoreSize = 1000; // not a multiple of 16
  EXPECT_THROW(Machine(p.program(), chip, image), ConfigError);
  ProgramBuilder big;
  big.bss(60000);
  big.halt();
  chip.localStoreSize = 32768;
  EXPECT_THROW(Machine(big.program(), chip, image), ConfigError);
}

} // namespace
} // namespace trax::sim
