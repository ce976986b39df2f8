// Microbenchmarks whose cycle counts are derived by hand (docs/timing.md
// "Validation"). Cycles are numbered from 0; an instruction issued in cycle c
// with latency L lets a dependent instruction issue in cycle c + L; the run
// takes (last halt's cycle + 1) cycles.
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

constexpr auto FADD = static_cast<unsigned>(Op::FADD);

TEST(Microbenchmark, DependentFaddChain) {
  // fadd k (k = 0..N-1) issues in cycle 2k (FPADD latency 2); halt reads
  // nothing and issues right after the last fadd, in cycle 2(N-1) + 1; so 2N
  // cycles in all.
  constexpr unsigned N = 10;
  ProgramBuilder p;
  for (unsigned k = 0; k < N; ++k)
    p.r(Op::FADD, t(0), t(0), t(0));
  p.halt();
  auto r = run(p);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, 2 * N);
  EXPECT_EQ(r.stats().total.issued, N + 1);
  EXPECT_EQ(r.stats().total.dependenceStalls[FADD],
            N - 1); // one cycle before each but the first
  test::expectCyclesAccountedFor(r.stats());

  // With the latency from the configuration: 5(N-1) + 2.
  auto slow = run(p, chip(), config("FPADD 5 2"));
  EXPECT_EQ(slow.stats().cycles, 5 * (N - 1) + 2);
  EXPECT_EQ(slow.stats().total.dependenceStalls[FADD], 4 * (N - 1));
}

TEST(Microbenchmark, IndependentOperationsContendForOneUnit) {
  // Two TPs, each M independent fmuls (to r0, so no register waits) then halt,
  // one FPMUL per TM. Rotating priority: TP0 wins the even cycles, TP1 the odd
  // ones, so TP0's fmuls issue in 0, 2, .., 2M-2 and TP1's in 1, 3, .., 2M-1.
  // TP0 halts in 2M-1 (BLT is free), TP1 in 2M: 2M + 1 cycles. Each TP loses
  // one cycle to the unit per fmul but its first (TP0) or last (TP1): 2(M-1)
  // + 1... counted exactly below.
  constexpr unsigned M = 8;
  ProgramBuilder p;
  for (unsigned k = 0; k < M; ++k)
    p.r(Op::FMUL, zero, t(1), t(2));
  p.halt();
  auto r = run(p, chip(1, 2));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, 2 * M + 1);
  const auto FPMUL = static_cast<unsigned>(isa::Unit::FPMUL);
  // TP0 waits in cycles 1, 3, .., 2M-3 (M-1 cycles); TP1 in 0, 2, .., 2M-2 (M
  // cycles).
  EXPECT_EQ(r.stats().total.unitStalls[FPMUL], 2 * M - 1);
  EXPECT_EQ(r.stats().total.haltedCycles, 1u); // TP0 in cycle 2M
  EXPECT_EQ(r.stats().total.unitIssues[FPMUL], 2 * M);
  test::expectCyclesAccountedFor(r.stats());

  // Two FPMULs: both issue every cycle (fmuls in 0..M-1); the halts compete for
  // one BLT: one in M, the other in M+1.
  auto two = run(p, chip(1, 2), config("FPMUL 2 2"));
  EXPECT_EQ(two.stats().cycles, M + 2);
  EXPECT_EQ(two.stats().total.unitStalls[FPMUL], 0u);
  EXPECT_EQ(two.stats().total.unitStalls[static_cast<unsigned>(isa::Unit::BLT)],
            1u);
}

TEST(Microbenchmark, ReciprocalLatency) {
  // frcp in 0 (FPINV, 16 cycles), the dependent fadd in 16, halt in 17.
  ProgramBuilder p;
  p.r(Op::FRCP, t(1), t(0));
  p.r(Op::FADD, t(2), t(1), t(1));
  p.halt();
  auto r = run(p);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, 18u);
  EXPECT_EQ(r.stats().total.dependenceStalls[static_cast<unsigned>(Op::FRCP)],
            15u);
  EXPECT_EQ(run(p, chip(), config("FPINV 8 1")).stats().cycles, 10u);
}

TEST(Microbenchmark, InstructionFetchLimitsIssue) {
  // Four TPs of nops and one icache bank with 2 fetches per cycle: cycle c
  // issues TPs c%4 and c%4 + 1, so each TP issues 2 of every 4 cycles; 10
  // instructions each take 20 cycles.
  ProgramBuilder p;
  for (unsigned k = 0; k < 9; ++k)
    p.i(Op::ADDI, zero, zero, 0);
  p.halt();
  auto r = run(p, chip(1, 4), config("INTADD 1 8\nBLT 1 8"));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, 20u);
  EXPECT_EQ(r.stats().total.fetchStalls,
            4u * 20 - 40 - r.stats().total.haltedCycles);
  test::expectCyclesAccountedFor(r.stats());
  // Enough fetch slots: one instruction per TP per cycle.
  EXPECT_EQ(run(p, chip(1, 4), config("INTADD 1 8\nBLT 1 8\nICACHE 1 1 4"))
                .stats()
                .cycles,
            10u);
}

TEST(Microbenchmark, InstructionCacheMisses) {
  // 8 nops and a halt (words 0-8) through an instruction cache of 16 words in
  // 4-word lines with 10-cycle fills (ICACHE 1 1 2 16 2 10). Word 0 misses in
  // c0: issue in 10, words 1-3 in 11-13; word 4 misses in 14: issue in 24,
  // 25-27; the halt (word 8) misses in 28 and issues in 38: 39 cycles, 3
  // misses, 3 x 10 cycles waiting.
  ProgramBuilder p;
  for (unsigned k = 0; k < 8; ++k)
    p.i(Op::ADDI, zero, zero, 0);
  p.halt();
  auto r = run(p, chip(), config("ICACHE 1 1 2 16 2 10"));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, 39u);
  EXPECT_EQ(r.stats().total.icacheMissStalls, 30u);
  EXPECT_EQ(r.stats().total.icache.misses, 3u);
  EXPECT_EQ(r.stats().total.icache.accesses, 9u);
  EXPECT_EQ(r.stats().total.icache.hits, 6u);
  test::expectCyclesAccountedFor(r.stats());
  // Two TPs on one cache: TP0 (first in c0 and c14, c28) starts each fill, TP1
  // waits for the same line (hit under miss); both issue together: 39 cycles.
  auto two = run(p, chip(1, 2),
                 config("ICACHE 1 1 2 16 2 10\nINTADD 1 2\n"
                        "BLT 1 2"));
  EXPECT_EQ(two.stats().cycles, 39u);
  EXPECT_EQ(two.stats().total.icache.misses, 3u);
  EXPECT_EQ(two.stats().total.icache.hitUnderMiss, 3u);
  EXPECT_EQ(two.stats().total.icacheMissStalls, 60u);
  test::expectCyclesAccountedFor(two.stats());
  // Without a capacity (the default, simtrax's) nothing misses: 9 cycles.
  EXPECT_EQ(run(p).stats().cycles, 9u);
}

TEST(Microbenchmark, L1HitL1MissL2HitAndDram) {
  // Default memory system: L1 latency 1, L2 latency 3, DRAM: controller 60,
  // tRCD 14, tCAS 14 cycles and a 5-cycle burst for a 64-byte line at 12.8
  // GB/s, 1 GHz.
  ProgramBuilder p;
  p.emit(Op::LUI, t(5), 0, 0, 2); // c0: t5 = 8192, one L1 capacity
  p.i(Op::LDG, t(0), zero,
      100); // c1: line 6 misses L1 and L2: reaches the L2 in 2,
            //     DRAM in 5, the bank in 65, data in 65+28+5 = 98
  p.i(Op::ADDI, t(2), t(0), 0); // c98
  p.i(Op::LDG, t(1), t(5),
      100); // c99: line 518, the same L1 slot: misses L1 and L2;
            //     L2 in 100, DRAM in 103, bank 2 of channel 2 in
            //     163, data in 163+28+5 = 196
  p.i(Op::ADDI, t(3), t(1), 0); // c196
  p.i(Op::LDG, t(4), zero,
      100); // c197: line 6 was evicted from L1, hits L2: L2 in
            //     198, data in 198+3 = 201
  p.i(Op::ADDI, t(6), t(4), 0);  // c201
  p.i(Op::LDG, t(7), zero, 101); // c202: L1 hit, data in 203
  p.i(Op::ADDI, t(8), t(7), 0);  // c203
  p.halt();                      // c204
  auto r = run(p);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  const TimingStats &s = r.stats();
  EXPECT_EQ(s.cycles, 205u);
  EXPECT_EQ(s.total.l1.accesses, 4u);
  EXPECT_EQ(s.total.l1.hits, 1u);
  EXPECT_EQ(s.total.l1.misses, 3u);
  ASSERT_EQ(s.l2.size(), 1u);
  EXPECT_EQ(s.l2[0].accesses, 3u);
  EXPECT_EQ(s.l2[0].hits, 1u);
  EXPECT_EQ(s.l2[0].misses, 2u);
  EXPECT_EQ(s.dram[2].reads, 2u);
  EXPECT_EQ(s.dram[2].rowEmpty, 2u);
  // The addis wait in 2..97, 100..195 and 198..200.
  EXPECT_EQ(s.total.memoryStalls, (98 - 2) + (196 - 100) + (201 - 198) + 0u);
  test::expectCyclesAccountedFor(s);

  // Flat memory latency (simtrax's --disable-usimm, MEMORY 100): the first
  // load's data come in 5 + 100 = 105, so every later cycle moves by 105 - 98 =
  // 7 for it and by (103 + 100) - 196 + 7 = 14 in all.
  auto flat = run(p, chip(), config("DRAM flat"));
  EXPECT_EQ(flat.stats().cycles, 205u + 14);
}

TEST(Microbenchmark, L1BankConflict) {
  // Two TPs load in the same cycle (c2). Lines 0 and 4 share L1 bank 0 of 4:
  // TP1 waits one cycle. Flat memory: TP0's data come in 3 (L2) + 3 + 100 =
  // 106, TP1's in 107; TP1's addi in 107 and halt in 108: 109 cycles. Lines 0
  // and 1 (banks 0 and 1) do not conflict: both in 106, halts in 107: 108
  // cycles.
  auto program = [](unsigned shift) {
    ProgramBuilder p;
    p.r(Op::THREADID, t(0), zero); // c0
    p.i(Op::SLLI, t(0), t(0),
        shift); // c1: word 64 * id (line 4 * id) or 16 * id (line id)
    p.i(Op::LDG, t(1), t(0), 0); // c2
    p.i(Op::ADDI, t(2), t(1), 0);
    p.halt();
    return p;
  };
  const TimingConfig c = config("INTADD 1 4\nBITWISE 1 4\nBLT 1 4\nDRAM flat");
  auto conflict = run(program(6), chip(1, 2), c);
  ASSERT_FALSE(conflict.result.fault) << conflict.result.fault->message;
  EXPECT_EQ(conflict.stats().cycles, 109u);
  EXPECT_EQ(conflict.stats().total.l1.bankConflicts, 1u);
  EXPECT_EQ(conflict.stats().total.bankConflictStalls, 1u);
  test::expectCyclesAccountedFor(conflict.stats());
  auto apart = run(program(4), chip(1, 2), c);
  EXPECT_EQ(apart.stats().cycles, 108u);
  EXPECT_EQ(apart.stats().total.l1.bankConflicts, 0u);
}

TEST(Microbenchmark, AtomicIncContention) {
  // 4 TMs x 8 TPs each issue atomicinc in cycle 0. The chip-wide unit serves
  // one per cycle in (cycle, TM, TP) order, i.e. thread-id order: thread k gets
  // k, is served in cycle k and resumes (ATOMIC latency 1) in k + 1, where it
  // halts. The run takes 32 + 1 cycles and the threads queue 0 + 1 + .. + 31
  // cycles. With the default latency 4: 32 + 4 cycles.
  ProgramBuilder p;
  p.r(Op::GINC, a0, zero);
  p.halt();
  for (unsigned hostThreads : {1u, 2u}) {
    auto r = run(p, chip(4, 8, hostThreads),
                 config("ICACHE 1 1 8\nBLT 1 8\nATOMIC 1"));
    ASSERT_FALSE(r.result.fault) << r.result.fault->message;
    EXPECT_EQ(r.stats().cycles, 33u);
    EXPECT_EQ(r.stats().atomics, 32u);
    EXPECT_EQ(r.stats().atomicQueueCycles, 31u * 32 / 2);
    for (uint32_t k = 0; k < 32; ++k)
      EXPECT_EQ(r.reg(a0, k), k);
    EXPECT_EQ(r.machine->globalRegister(0), 32u);
    test::expectCyclesAccountedFor(r.stats());
    EXPECT_EQ(run(p, chip(4, 8, hostThreads), config("ICACHE 1 1 8\nBLT 1 8"))
                  .stats()
                  .cycles,
              36u);
  }
}

TEST(Microbenchmark, BarrierWaitsForTheLastArrival) {
  // TP0 branches over the work and reaches the barrier in c2; TP1 runs frcp in
  // c2 and the dependent fadd in c18, the barrier in c19. Release after the
  // last arrival + 1 (BARRIER 1): both halt in c20; 21 cycles. TP0 waits at the
  // barrier from c3 to c19: 17 cycles. With the default latency 4: 24 cycles.
  ProgramBuilder p;
  auto skip = p.newLabel();
  p.r(Op::THREADID, t(0), zero);       // c0
  p.branch(Op::BEQ, t(0), zero, skip); // c1
  p.r(Op::FRCP, t(1), t(1));           // c2 (TP1)
  p.r(Op::FADD, t(2), t(1), t(1));     // c18
  p.bind(skip);
  p.op0(Op::BARRIER); // TP0 c2, TP1 c19
  p.halt();           // c20
  auto r = run(p, chip(1, 2), config("INTADD 1 2\nBLT 1 2\nBARRIER 1"));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, 21u);
  EXPECT_EQ(r.stats().barriers, 1u);
  EXPECT_EQ(r.stats().total.syncStalls, 17u);
  test::expectCyclesAccountedFor(r.stats());
  EXPECT_EQ(run(p, chip(1, 2), config("INTADD 1 2\nBLT 1 2")).stats().cycles,
            24u);
}

} // namespace
} // namespace trax::timing
