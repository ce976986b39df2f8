// The per-instruction accounting (PcProfile.h): issues and stall cycles land
// on the pc of the instruction issued after the stall, by cause, with counts
// derived by hand (cycles numbered as in MicrobenchmarkTest.cpp), and the
// profile adds up to the run's statistics for any number of host threads.
#include "TimingTestUtil.h"

#include <gtest/gtest.h>

namespace trax::timing {
namespace {

using isa::Op;
using sim::ProgramBuilder;
using namespace sim::reg;
using test::chip;
using test::config;
using test::run;

TimingOptions profiling(PcProfile &profile) {
  TimingOptions o;
  o.profile = &profile;
  return o;
}

// Summed over pcs, issues and each cause equal the run's statistics.
void expectProfileMatchesStats(const PcProfile &profile, const TimingStats &s) {
  PcCounters sum;
  for (const PcCounters &c : profile.pcs)
    sum += c;
  EXPECT_EQ(sum.issued, s.total.issued);
  uint64_t dependence = 0;
  for (uint64_t n : s.total.dependenceStalls)
    dependence += n;
  uint64_t unit = 0;
  for (uint64_t n : s.total.unitStalls)
    unit += n;
  EXPECT_EQ(sum.stall(StallCause::Dependence), dependence);
  EXPECT_EQ(sum.stall(StallCause::Memory), s.total.memoryStalls);
  EXPECT_EQ(sum.stall(StallCause::BankConflict), s.total.bankConflictStalls);
  EXPECT_EQ(sum.stall(StallCause::Unit), unit);
  EXPECT_EQ(sum.stall(StallCause::Fetch), s.total.fetchStalls);
  EXPECT_EQ(sum.stall(StallCause::Sync), s.total.syncStalls);
  EXPECT_EQ(sum.stall(StallCause::IcacheMiss), s.total.icacheMissStalls);
  EXPECT_EQ(profile.cycles, s.cycles);
}

TEST(PcProfile, StallsAreChargedToTheInstructionIssuedAfterThem) {
  ProgramBuilder p;
  p.r(Op::FRCP, t(1), t(0));       // pc0, c0 (FPINV: 16 cycles)
  p.r(Op::FADD, t(2), t(1), t(1)); // pc1, c16: waited 1..15 for t1
  p.r(Op::GINC, a0, zero);         // pc2, c17: served in 17, result in 21
  p.i(Op::ADDI, t(4), a0, 0);      // pc3, c21: waited 18..20 (sync)
  p.halt();                        // pc4, c22: 23 cycles
  PcProfile profile;
  auto r = run(p, chip(), config(), 4, 4, profiling(profile));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, 23u);
  ASSERT_EQ(profile.pcs.size(), 5u + 1); // and the end of .text
  for (uint32_t pc = 0; pc < 5; ++pc)
    EXPECT_EQ(profile.pcs[pc].issued, 1u) << "pc " << pc;
  EXPECT_EQ(profile.pcs[0].stallCycles(), 0u);
  EXPECT_EQ(profile.pcs[1].stall(StallCause::Dependence), 15u);
  EXPECT_EQ(profile.pcs[1].stallCycles(), 15u);
  EXPECT_EQ(profile.pcs[2].stallCycles(), 0u);
  EXPECT_EQ(profile.pcs[3].stall(StallCause::Sync), 3u);
  EXPECT_EQ(profile.pcs[3].stallCycles(), 3u);
  EXPECT_EQ(profile.pcs[4].stallCycles(), 0u);
  EXPECT_EQ(profile.pcs[5].issued + profile.pcs[5].stallCycles(), 0u);
  expectProfileMatchesStats(profile, r.stats());
}

TEST(PcProfile, UnitContentionOnEachFmul) {
  // MicrobenchmarkTest's IndependentOperationsContendForOneUnit: TP0 issues
  // fmul k in 2k, TP1 in 2k + 1. TP0 waits one cycle before each fmul but the
  // first, TP1 one before each: the unit stalls are 1 at pc0, 2 at pcs 1..7.
  constexpr unsigned M = 8;
  ProgramBuilder p;
  for (unsigned k = 0; k < M; ++k)
    p.r(Op::FMUL, zero, t(1), t(2));
  p.halt();
  PcProfile profile;
  auto r = run(p, chip(1, 2), config(), 4, 4, profiling(profile));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  ASSERT_EQ(profile.pcs.size(), M + 2); // and the end of .text
  for (uint32_t pc = 0; pc <= M; ++pc) {
    EXPECT_EQ(profile.pcs[pc].issued, 2u) << "pc " << pc;
    EXPECT_EQ(profile.pcs[pc].stall(StallCause::Unit), pc == 0   ? 1u
                                                       : pc == M ? 0u
                                                                 : 2u)
        << "pc " << pc;
    EXPECT_EQ(profile.pcs[pc].stallCycles(),
              profile.pcs[pc].stall(StallCause::Unit));
  }
  expectProfileMatchesStats(profile, r.stats());
}

TEST(PcProfile, SameForOneAndTwoHostThreads) {
  // MicrobenchmarkTest's AtomicIncContention with ATOMIC 4: thread k is served
  // in k and resumes in k + 4 at the halt, so the halt (pc1) carries
  // sum(k + 3) = 496 + 96 sync cycles.
  ProgramBuilder p;
  p.r(Op::GINC, a0, zero);
  p.halt();
  std::vector<PcProfile> profiles(2);
  for (unsigned hostThreads : {1u, 2u}) {
    PcProfile &profile = profiles[hostThreads - 1];
    auto r = run(p, chip(4, 8, hostThreads), config("ICACHE 1 1 8\nBLT 1 8"), 4,
                 4, profiling(profile));
    ASSERT_FALSE(r.result.fault) << r.result.fault->message;
    EXPECT_EQ(profile.pcs[0].issued, 32u);
    EXPECT_EQ(profile.pcs[1].issued, 32u);
    EXPECT_EQ(profile.pcs[1].stall(StallCause::Sync), 592u);
    expectProfileMatchesStats(profile, r.stats());
  }
  for (size_t pc = 0; pc < profiles[0].pcs.size(); ++pc) {
    EXPECT_EQ(profiles[0].pcs[pc].issued, profiles[1].pcs[pc].issued);
    EXPECT_EQ(profiles[0].pcs[pc].stalls, profiles[1].pcs[pc].stalls);
  }
}

TEST(PcProfile, InstructionCacheMissesOnTheWordThatMissed) {
  // MicrobenchmarkTest's InstructionCacheMisses: words 0, 4 and 8 start a line
  // and each waits 10 cycles for its fill.
  ProgramBuilder p;
  for (unsigned k = 0; k < 8; ++k)
    p.i(Op::ADDI, zero, zero, 0);
  p.halt();
  PcProfile profile;
  auto r =
      run(p, chip(), config("ICACHE 1 1 2 16 2 10"), 4, 4, profiling(profile));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  for (uint32_t pc = 0; pc < 9; ++pc)
    EXPECT_EQ(profile.pcs[pc].stall(StallCause::IcacheMiss),
              pc % 4 == 0 ? 10u : 0u)
        << "pc " << pc;
  EXPECT_STREQ(stallCauseName(StallCause::IcacheMiss), "icache-miss");
  expectProfileMatchesStats(profile, r.stats());
}

// Counts what the observer hook reports.
struct CountingObserver final : sim::InstructionObserver {
  unsigned lanes = 0;
  std::vector<uint64_t> perPc;
  std::vector<int64_t> lastCycle; // per thread, to check program order
  bool ordered = true;
  void begin(unsigned l, uint32_t threads) override {
    lanes = l;
    lastCycle.assign(threads, -1);
  }
  void executed(unsigned lane, const sim::ThreadState &t, uint32_t pc,
                uint64_t cycle) override {
    if (lane != t.core || int64_t(cycle) <= lastCycle[t.id])
      ordered = false;
    lastCycle[t.id] = int64_t(cycle);
    if (perPc.size() <= pc)
      perPc.resize(pc + 1);
    ++perPc[pc];
  }
};

TEST(PcProfile, ObserverSeesEveryIssueWithItsCycle) {
  ProgramBuilder p;
  p.r(Op::FRCP, t(1), t(0));
  p.r(Op::FADD, t(2), t(1), t(1));
  p.halt();
  CountingObserver observer;
  TimingOptions o;
  o.observer = &observer;
  auto r = run(p, chip(2, 2, 2), config(), 4, 4, o);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(observer.lanes, 2u);
  EXPECT_TRUE(observer.ordered);
  EXPECT_EQ(observer.perPc, (std::vector<uint64_t>{4, 4, 4}));
  EXPECT_EQ(observer.lastCycle[0], 17); // the halt, after the fadd in 16
}

} // namespace
} // namespace trax::timing
