// Global registers, barrier and semaphores: resolved serially in thread-id
// order, so the values handed out do not depend on host threads.
#include "TestUtil.h"

#include <gtest/gtest.h>

namespace trax::sim {
namespace {

using isa::Op;
using namespace reg;
using test::runProgram;

TEST(Sync, GlobalRegisterOperations) {
  ProgramBuilder p;
  p.li(a0, 3); // register number
  p.li(a1, 10);
  p.r(Op::GSET, 0, a0, a1); // G3 = 10
  p.r(Op::GINC, s(0), a0);  // 10, G3 = 11
  p.r(Op::GDEC, s(1), a0);  // 11, G3 = 10
  p.li(a2, 5);
  p.r(Op::GADD, s(2), a0, a2); // 10, G3 = 15
  p.li(a2, 16);
  p.r(Op::GINCRESET, s(3), a0, a2); // 15, G3 = 0 (15 + 1 reaches 16)
  p.r(Op::GREAD, s(4), a0);         // 0
  p.r(Op::GINCRESET, s(5), a0, a2); // 0, G3 = 1
  p.r(Op::GREAD, s(6), a0);
  p.halt();
  auto r = runProgram(p);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.reg(s(0)), 10u);
  EXPECT_EQ(r.reg(s(1)), 11u);
  EXPECT_EQ(r.reg(s(2)), 10u);
  EXPECT_EQ(r.reg(s(3)), 15u);
  EXPECT_EQ(r.reg(s(4)), 0u);
  EXPECT_EQ(r.reg(s(5)), 0u);
  EXPECT_EQ(r.reg(s(6)), 1u);
  EXPECT_EQ(r.machine->globalRegister(3), 1u);
}

TEST(Sync, AtomicIncHandsOutValuesInThreadIdOrder) {
  ProgramBuilder p;
  p.r(Op::GINC, a0, zero);
  p.r(Op::GINC, a1, zero);
  p.halt();
  for (unsigned hostThreads : {1u, 2u, 3u}) {
    ChipConfig chip = test::smallChip(2, 4);
    chip.hostThreads = hostThreads;
    auto r = runProgram(p, chip);
    ASSERT_FALSE(r.result.fault);
    for (uint32_t k = 0; k < 8; ++k) {
      EXPECT_EQ(r.reg(a0, k), k);
      EXPECT_EQ(r.reg(a1, k), 8 + k);
    }
  }
}

TEST(Sync, BarrierWaitsForEveryThread) {
  // Thread k stores k+1 to global word 100+k, barrier, then reads its
  // neighbour's word.
  ProgramBuilder p;
  p.r(Op::THREADID, a0, 0);
  auto skip = p.newLabel();
  p.branch(Op::BNE, a0, zero, skip); // thread 0 first burns time
  p.li(t(0), 5000);
  auto spin = p.newLabel();
  p.bind(spin);
  p.i(Op::ADDI, t(0), t(0), -1);
  p.branch(Op::BNE, t(0), zero, spin);
  p.bind(skip);
  p.i(Op::ADDI, a1, a0, 1);
  p.store(Op::STG, a1, a0, 100);
  p.op0(Op::BARRIER);
  p.i(Op::ADDI, a2, a0, 1);
  p.i(Op::ANDI, a2, a2, 7);
  p.i(Op::LDG, a3, a2, 100);
  p.op0(Op::BARRIER);
  p.halt();
  ChipConfig chip = test::smallChip(2, 4);
  chip.quantum = 100; // thread 0 needs many rounds to reach the barrier
  chip.hostThreads = 2;
  auto r = runProgram(p, chip);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  for (uint32_t k = 0; k < 8; ++k)
    EXPECT_EQ(r.reg(a3, k), (k + 1) % 8 + 1);
}

TEST(Sync, SemaphoreGivesMutualExclusion) {
  // Each thread: acquire, read-modify-write global word 200 over several
  // rounds, release.
  ProgramBuilder p;
  p.r(Op::SEMACQ, 0, zero);
  p.i(Op::LDG, t(0), zero, 200);
  p.li(t(1), 300);
  auto spin = p.newLabel();
  p.bind(spin);
  p.i(Op::ADDI, t(1), t(1), -1);
  p.branch(Op::BNE, t(1), zero, spin);
  p.i(Op::ADDI, t(0), t(0), 1);
  p.store(Op::STG, t(0), zero, 200);
  p.r(Op::SEMREL, 0, zero);
  p.halt();
  ChipConfig chip = test::smallChip(1, 6);
  chip.quantum = 50;
  chip.hostThreads = 2;
  auto r = runProgram(p, chip);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.machine->readGlobal(200), 6u);
}

TEST(Sync, OutputIsWrittenInThreadIdOrderEveryRound) {
  ProgramBuilder p;
  p.r(Op::THREADID, a0, 0);
  p.r(Op::PRINTI, 0, a0);
  p.r(Op::GINC, a1, zero); // ends the round
  p.i(Op::ADDI, a0, a0, 100);
  p.r(Op::PRINTI, 0, a0);
  p.halt();
  ChipConfig chip = test::smallChip(1, 3);
  chip.hostThreads = 2;
  auto r = runProgram(p, chip);
  EXPECT_EQ(r.output, "0\n1\n2\n100\n101\n102\n");
}

} // namespace
} // namespace trax::sim
