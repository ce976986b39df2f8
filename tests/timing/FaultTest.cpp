// Faulting and deadlocking programs stop the cycle-level run with the
// functional simulator's report (thread, TM, TP, pc, instruction, address),
// never a hang or a crash.
#include "TimingTestUtil.h"

#include <gtest/gtest.h>

namespace trax::timing {
namespace {

using isa::Op;
using sim::ProgramBuilder;
using namespace sim::reg;

TEST(TimingFault, GlobalLoadOutOfRange) {
  ProgramBuilder p;
  p.li(a0, 0x7fffffff);
  p.i(Op::LDG, a1, a0, 0);
  p.halt();
  auto r = test::run(p, test::chip(2, 2, 2));
  ASSERT_TRUE(r.result.fault);
  EXPECT_EQ(r.result.fault->kind, sim::FaultKind::GlobalOutOfRange);
  EXPECT_EQ(r.result.fault->thread, 0u);
  EXPECT_NE(r.result.fault->message.find("ldg"), std::string::npos)
      << r.result.fault->message;
  EXPECT_NE(r.result.fault->message.find("0x7fffffff"), std::string::npos);
}

TEST(TimingFault, DivisionByZeroOnOneThread) {
  ProgramBuilder p;
  auto skip = p.newLabel();
  p.r(Op::THREADID, t(0), zero);
  p.li(t(1), 3);
  p.branch(Op::BNE, t(0), t(1), skip);
  p.r(Op::DIV, t(2), t(0), zero);
  p.bind(skip);
  p.halt();
  auto r = test::run(p, test::chip(2, 2, 1));
  ASSERT_TRUE(r.result.fault);
  EXPECT_EQ(r.result.fault->kind, sim::FaultKind::DivisionByZero);
  EXPECT_EQ(r.result.fault->thread, 3u);
  EXPECT_EQ(r.result.fault->core, 1u);
  EXPECT_EQ(r.result.fault->tp, 1u);
}

TEST(TimingFault, SemaphoreDeadlockIsReported) {
  ProgramBuilder p;
  p.r(Op::SEMACQ, 0, zero);
  p.r(Op::SEMACQ, 0, zero); // the second acquire waits for itself
  p.halt();
  auto r = test::run(p, test::chip(1, 1));
  ASSERT_TRUE(r.result.fault);
  EXPECT_EQ(r.result.fault->kind, sim::FaultKind::Deadlock);
  EXPECT_NE(r.result.fault->message.find("semaphore"), std::string::npos)
      << r.result.fault->message;
}

TEST(TimingFault, BarrierAfterOthersHaltedOpens) {
  // docs/isa.md: a barrier needs every thread that has not halted.
  ProgramBuilder p;
  auto wait = p.newLabel();
  p.r(Op::THREADID, t(0), zero);
  p.branch(Op::BEQ, t(0), zero, wait);
  p.halt();
  p.bind(wait);
  p.op0(Op::BARRIER);
  p.halt();
  auto r = test::run(p, test::chip(1, 4));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().barriers, 1u);
}

TEST(TimingFault, InstructionLimit) {
  ProgramBuilder p;
  auto loop = p.newLabel();
  p.bind(loop);
  p.jal(zero, loop);
  sim::ChipConfig c = test::chip(1, 1);
  c.maxInstructions = 1000;
  auto r = test::run(p, c);
  ASSERT_TRUE(r.result.fault);
  EXPECT_EQ(r.result.fault->kind, sim::FaultKind::InstructionLimit);
}

} // namespace
} // namespace trax::timing
