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

TEST(TimingFault, BarrierAfterOthersHaltedIsADeadlock) {
  // docs/isa.md: a thread that has halted never arrives at a barrier, so
  // thread 0 waits for ever: a deadlock report that says where every thread is.
  ProgramBuilder p;
  auto wait = p.newLabel();
  p.r(Op::THREADID, t(0), zero);       // pc 0
  p.branch(Op::BEQ, t(0), zero, wait); // pc 1
  p.halt();                            // pc 2: threads 1-3
  p.bind(wait);
  p.op0(Op::BARRIER); // pc 3: thread 0
  p.halt();
  auto r = test::run(p, test::chip(1, 4));
  ASSERT_TRUE(r.result.fault);
  const sim::FaultReport &f = *r.result.fault;
  EXPECT_EQ(f.kind, sim::FaultKind::Deadlock);
  EXPECT_EQ(f.thread, 0u);
  EXPECT_NE(f.message.find("1 threads wait at a barrier, 0 wait for a "
                           "semaphore, 3 have halted"),
            std::string::npos)
      << f.message;
  ASSERT_EQ(f.threadPlaces.size(), 4u);
  EXPECT_EQ(f.threadPlaces[0].status, sim::ThreadStatus::BarrierWait);
  EXPECT_EQ(f.threadPlaces[0].pc, f.pc);
  for (uint32_t k = 1; k < 4; ++k) {
    EXPECT_EQ(f.threadPlaces[k].thread, k);
    EXPECT_EQ(f.threadPlaces[k].status, sim::ThreadStatus::Halted);
    EXPECT_EQ(f.threadPlaces[k].pc, f.pc - 4); // the halt before the barrier
  }
  EXPECT_EQ(r.stats().barriers, 0u);
}

TEST(TimingFault, CycleLimitSaysWhereEveryThreadIs) {
  // Thread 0 halts at once; the other three spin. With --max-cycles 100 the
  // run stops after cycle 99 with a report on the lowest unfinished thread.
  ProgramBuilder p;
  auto spin = p.newLabel();
  p.r(Op::THREADID, t(0), zero);       // pc 0
  p.branch(Op::BNE, t(0), zero, spin); // pc 1
  p.halt();                            // pc 2
  p.bind(spin);
  p.jal(zero, spin); // pc 3
  for (unsigned hostThreads : {1u, 2u}) {
    TimingOptions o;
    o.maxCycles = 100;
    auto r =
        test::run(p, test::chip(2, 2, hostThreads), test::config(), 4, 4, o);
    ASSERT_TRUE(r.result.fault);
    const sim::FaultReport &f = *r.result.fault;
    EXPECT_EQ(f.kind, sim::FaultKind::CycleLimit);
    EXPECT_EQ(f.thread, 1u);
    EXPECT_NE(f.message.find("the run reached cycle 100: 3 threads still run, "
                             "0 wait at a barrier, 0 wait for a semaphore, 1 "
                             "have halted"),
              std::string::npos)
        << f.message;
    EXPECT_EQ(r.stats().cycles, 100u);
    ASSERT_EQ(f.threadPlaces.size(), 4u);
    EXPECT_EQ(f.threadPlaces[0].status, sim::ThreadStatus::Halted);
    for (uint32_t k = 1; k < 4; ++k)
      EXPECT_EQ(f.threadPlaces[k].pc, f.pc); // the jump at pc 3
    test::expectCyclesAccountedFor(r.stats());
  }
  // A run that ends in time is not affected.
  ProgramBuilder quick;
  quick.halt();
  TimingOptions o;
  o.maxCycles = 1;
  auto r = test::run(quick, test::chip(), test::config(), 4, 4, o);
  EXPECT_FALSE(r.result.fault);
  EXPECT_EQ(r.stats().cycles, 1u);
}

TEST(TimingFault, StopCycleStopsAfterCycleNMinusOne) {
  ProgramBuilder p;
  auto spin = p.newLabel();
  p.bind(spin);
  p.jal(zero, spin);
  TimingOptions o;
  o.stopCycle = 77;
  // Two BLT units per TM: each TP jumps every cycle.
  auto r = test::run(p, test::chip(2, 2), test::config("BLT 1 2"), 4, 4, o);
  EXPECT_FALSE(r.result.fault);
  EXPECT_TRUE(r.stats().stopped);
  EXPECT_EQ(r.stats().cycles, 77u);
  EXPECT_EQ(r.stats().total.issued, 4u * 77); // one jump per TP per cycle
  test::expectCyclesAccountedFor(r.stats());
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
