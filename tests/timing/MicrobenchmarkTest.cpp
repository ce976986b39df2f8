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

// One instruction of each functional unit, emitted as a dependent chain link
// (reads and writes t0) or as an independent operation (writes r0, which
// nothing waits for).
struct UnitCase {
  isa::Unit unit;
  Op op;
  bool oneSource; // rd, rs1 (frcp, fcvt) instead of rd, rs1, rs2
  // simtrax's defaults (the issue's list): latency, units per TM.
  uint32_t latency, count;
};
constexpr UnitCase UnitCases[] = {
    {isa::Unit::INTADD, Op::ADD, false, 1, 1},
    {isa::Unit::BITWISE, Op::XOR, false, 1, 1},
    {isa::Unit::INTMUL, Op::MUL, false, 1, 1},
    {isa::Unit::FPADD, Op::FADD, false, 2, 2},
    {isa::Unit::FPMUL, Op::FMUL, false, 2, 1},
    {isa::Unit::FPMIN, Op::FMIN, false, 1, 1},
    {isa::Unit::FPCMP, Op::FEQ, false, 1, 1},
    {isa::Unit::FPINV, Op::FRCP, true, 16, 1},
    {isa::Unit::CONV, Op::FCVT_S_W, true, 1, 1},
};
void emitUnitOp(ProgramBuilder &p, const UnitCase &u, unsigned rd) {
  if (u.oneSource)
    p.r(u.op, rd, t(0));
  else
    p.r(u.op, rd, t(0), t(0));
}

TEST(Microbenchmark, EveryUnitsLatencyComesFromTheConfiguration) {
  // N dependent operations of one unit, then halt: operation k issues in
  // k x L (L the unit's latency), halt right after the last, in (N-1)L + 1:
  // (N-1)L + 2 cycles, and L-1 cycles of dependence stalls before each but
  // the first, charged to the unit's opcode. Checked with simtrax's default
  // latency (no configuration line) and with 7 from a configuration line.
  constexpr unsigned N = 6;
  for (const UnitCase &u : UnitCases) {
    const char *name = isa::unitName(u.unit);
    ProgramBuilder p;
    for (unsigned k = 0; k < N; ++k)
      emitUnitOp(p, u, t(0));
    p.halt();
    for (uint32_t latency : {u.latency, 7u}) {
      auto r = run(p, chip(),
                   config(latency == u.latency ? ""
                                               : std::string(name) + " " +
                                                     std::to_string(latency)));
      ASSERT_FALSE(r.result.fault) << name << ": " << r.result.fault->message;
      EXPECT_EQ(r.stats().cycles, (N - 1) * latency + 2) << name << latency;
      EXPECT_EQ(r.stats().total.dependenceStalls[static_cast<unsigned>(u.op)],
                (N - 1) * (latency - 1))
          << name << latency;
      test::expectCyclesAccountedFor(r.stats());
    }
  }
}

TEST(Microbenchmark, BranchLatency) {
  // N branches, each to the next instruction: after a branch the next
  // instruction issues BLT cycles later; branches in 0, L, .., (N-1)L, halt
  // in NL: NL + 1 cycles (N + 1 with simtrax's BLT 1).
  constexpr unsigned N = 5;
  ProgramBuilder p;
  for (unsigned k = 0; k < N; ++k) {
    auto next = p.newLabel();
    p.branch(Op::BEQ, zero, zero, next);
    p.bind(next);
  }
  p.halt();
  auto r = run(p);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, N + 1);
  EXPECT_EQ(run(p, chip(), config("BLT 3")).stats().cycles, 3 * N + 1);
}

TEST(Microbenchmark, LocalStoreLatency) {
  // A local word is made to hold its own address (addi in c0, sw in c1), then
  // N loads lw t0, 0(t0) each wait for the last: in 2, 2 + L, ..,
  // 2 + (N-1)L, halt next: (N-1)L + 4 cycles with LOCAL L.
  constexpr unsigned N = 5;
  ProgramBuilder q;
  const uint32_t self = q.bss(4);
  q.i(Op::ADDI, t(0), zero, static_cast<int32_t>(self)); // c0
  q.store(Op::SW, t(0), t(0), 0); // c1: local word `self` = self
  for (unsigned k = 0; k < N; ++k)
    q.i(Op::LW, t(0), t(0), 0); // c2, c2 + L, ..
  q.halt();
  for (uint32_t latency : {1u, 4u}) { // the default, then LOCAL 4
    auto r = run(q, chip(), config(latency == 1 ? "" : "LOCAL 4"));
    ASSERT_FALSE(r.result.fault) << r.result.fault->message;
    EXPECT_EQ(r.stats().cycles, (N - 1) * latency + 4) << latency;
    EXPECT_EQ(r.reg(t(0)), self);
    // The data caches see global loads only.
    EXPECT_EQ(r.stats().total.l1.accesses + r.stats().total.l1.stores, 0u);
    EXPECT_EQ(r.stats().total.dependenceStalls[static_cast<unsigned>(Op::LW)],
              (N - 1) * (latency - 1));
  }
  // Each TP has its own local store: two TPs load every cycle with no
  // contention (N loads in 2..N+1 on both), their halts share the one BLT:
  // N + 4 cycles.
  ProgramBuilder both;
  const uint32_t w = both.bss(4);
  both.i(Op::ADDI, t(0), zero, static_cast<int32_t>(w));
  both.store(Op::SW, t(0), t(0), 0);
  for (unsigned k = 0; k < N; ++k)
    both.i(Op::LW, t(1), t(0), 0);
  both.halt();
  auto two = run(both, chip(1, 2), config("INTADD 1 2\nLOCAL 1"));
  ASSERT_FALSE(two.result.fault) << two.result.fault->message;
  EXPECT_EQ(two.stats().cycles, N + 4);
}

TEST(Microbenchmark, EveryUnitsCountPerTm) {
  // Two TPs of one TM, each M independent operations of a unit then halt.
  // One unit per TM: they alternate (rotating priority), TP1's last in 2M-1,
  // its halt in 2M: 2M + 1 cycles. Two units: both issue every cycle, the
  // halts share one BLT: M + 2. On two TMs (one TP each) the units are not
  // shared: M + 1. Without a configuration line: simtrax's count.
  constexpr unsigned M = 6;
  for (const UnitCase &u : UnitCases) {
    const std::string name = isa::unitName(u.unit);
    ProgramBuilder p;
    for (unsigned k = 0; k < M; ++k)
      emitUnitOp(p, u, zero);
    p.halt();
    const std::string lat = " " + std::to_string(u.latency);
    EXPECT_EQ(run(p, chip(1, 2)).stats().cycles,
              u.count == 1 ? 2 * M + 1 : M + 2)
        << name;
    auto one = run(p, chip(1, 2), config(name + lat + " 1"));
    ASSERT_FALSE(one.result.fault) << name;
    EXPECT_EQ(one.stats().cycles, 2 * M + 1) << name;
    EXPECT_EQ(one.stats().total.unitStalls[static_cast<unsigned>(u.unit)],
              2 * M - 1)
        << name;
    EXPECT_EQ(run(p, chip(1, 2), config(name + lat + " 2")).stats().cycles,
              M + 2)
        << name;
    EXPECT_EQ(run(p, chip(2, 1), config(name + lat + " 1")).stats().cycles,
              M + 1)
        << name;
  }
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

TEST(Microbenchmark, ScoreboardOrdersWritesOfOneRegister) {
  // frcp t1 in c0 (result in 16); addi t1 reads nothing in flight but writes
  // t1, which may not have two writes in flight: it waits until 16, the halt
  // behind it (in order) issues in 17: 18 cycles, 15 stall cycles charged to
  // frcp. Writing t2 instead: addi in 1, halt in 2, and the run lasts until
  // the last halt (3 cycles; the frcp's result is never waited for).
  for (bool sameRegister : {true, false}) {
    ProgramBuilder p;
    p.r(Op::FRCP, t(1), t(0));
    p.i(Op::ADDI, sameRegister ? t(1) : t(2), zero, 1);
    p.halt();
    auto r = run(p);
    ASSERT_FALSE(r.result.fault) << r.result.fault->message;
    EXPECT_EQ(r.stats().cycles, sameRegister ? 18u : 3u);
    EXPECT_EQ(r.stats().total.dependenceStalls[static_cast<unsigned>(Op::FRCP)],
              sameRegister ? 15u : 0u);
    if (sameRegister) // the later write wins
      EXPECT_EQ(r.reg(t(1)), 1u);
  }
}

TEST(Microbenchmark, ClockReadsTheCycle) {
  // clock in c0; frcp in 1 (16 cycles), a dependent fadd in 17, clock in 18.
  ProgramBuilder p;
  p.r(Op::CLOCK, t(0), zero);
  p.r(Op::FRCP, t(1), t(1));
  p.r(Op::FADD, t(2), t(1), t(1));
  p.r(Op::CLOCK, t(3), zero);
  p.halt();
  auto r = run(p);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.reg(t(0)), 0u);
  EXPECT_EQ(r.reg(t(3)), 18u);
  EXPECT_EQ(r.stats().cycles, 20u);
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

TEST(Microbenchmark, InstructionCacheCountAndBanks) {
  // Two TPs, 9 nops and a halt each (enough INTADD and BLT units for both).
  // One cache, one bank, one fetch per cycle: one issue per cycle for the TM
  // (TP0 in even cycles, TP1 in odd ones): 20 cycles, 19 fetch stalls. Two
  // caches (TP p uses cache p mod 2): 10 cycles. One cache of two banks (word
  // k in bank k mod 2): in c0 both want word 0 (bank 0) and TP1 waits; from
  // then on they are a word apart, in different banks: 11 cycles, 1 stall.
  ProgramBuilder p;
  for (unsigned k = 0; k < 9; ++k)
    p.i(Op::ADDI, zero, zero, 0);
  p.halt();
  const std::string units = "INTADD 1 2\nBLT 1 2\n";
  auto oneBank = run(p, chip(1, 2), config(units + "ICACHE 1 1 1"));
  ASSERT_FALSE(oneBank.result.fault) << oneBank.result.fault->message;
  EXPECT_EQ(oneBank.stats().cycles, 20u);
  EXPECT_EQ(oneBank.stats().total.fetchStalls, 19u);
  test::expectCyclesAccountedFor(oneBank.stats());
  EXPECT_EQ(run(p, chip(1, 2), config(units + "ICACHE 2 1 1")).stats().cycles,
            10u);
  auto twoBanks = run(p, chip(1, 2), config(units + "ICACHE 1 2 1"));
  EXPECT_EQ(twoBanks.stats().cycles, 11u);
  EXPECT_EQ(twoBanks.stats().total.fetchStalls, 1u);
  test::expectCyclesAccountedFor(twoBanks.stats());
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

TEST(Microbenchmark, InstructionCacheFillReachesItsTpDespiteEviction) {
  // Two TPs on one instruction cache of a single 4-word line (ICACHE 1 1 2 4 2
  // 10) that go different ways: a fill hands its word to the TP that waits for
  // it even if another TP's miss has replaced the line since. (Before, TPs
  // sharing a small cache evicted each other's lines for ever: a livelock.)
  // c0: TP0 misses line 0 (ready c10), TP1 waits for the same fill. c10 both
  // issue threadid, c11 beq (BLT 1). c12: TP0 wants word 8 (line 2): miss,
  // ready c22; TP1 then wants word 2, but the line is line 2 now: miss, ready
  // c22. c22: both get their words (TP0 halts, TP1 word 2), c23 word 3 hits,
  // c24 word 4 (line 1) misses, issues (halt) in c34: 35 cycles, 4 misses.
  // 8 fetches: hits are the 3 words no fill brought (TP0's beq, TP1's beq and
  // word 3); TP1's wait in c0 is a hit under miss.
  ProgramBuilder p;
  auto tp0 = p.newLabel();
  p.r(Op::THREADID, t(0), zero);      // word 0
  p.branch(Op::BEQ, t(0), zero, tp0); // word 1
  p.i(Op::ADDI, zero, zero, 0);       // word 2 (TP1)
  p.i(Op::ADDI, zero, zero, 0);       // word 3
  p.halt();                           // word 4
  for (unsigned k = 5; k < 8; ++k)
    p.i(Op::ADDI, zero, zero, 0);
  p.bind(tp0);
  p.halt();              // word 8 (TP0)
  TimingOptions limited; // a livelock ends as a cycle-limit fault, not a hang
  limited.maxCycles = 1000;
  auto r =
      run(p, chip(1, 2), config("ICACHE 1 1 2 4 2 10\nINTADD 1 2\nBLT 1 2"), 4,
          4, limited);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  EXPECT_EQ(r.stats().cycles, 35u);
  EXPECT_EQ(r.stats().total.issued, 8u);
  EXPECT_EQ(r.stats().total.icache.misses, 4u);
  EXPECT_EQ(r.stats().total.icache.accesses, 8u);
  EXPECT_EQ(r.stats().total.icache.hits, 3u);
  EXPECT_EQ(r.stats().total.icache.hitUnderMiss, 1u);
  test::expectCyclesAccountedFor(r.stats());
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

// Each thread loads global word (id << shift) in c2 (after threadid in c0 and
// slli in c1) and uses it: the bank-conflict microbenchmarks choose the shift.
ProgramBuilder loadAtThreadStride(unsigned shift) {
  ProgramBuilder p;
  p.r(Op::THREADID, t(0), zero);    // c0
  p.i(Op::SLLI, t(0), t(0), shift); // c1
  p.i(Op::LDG, t(1), t(0), 0);      // c2
  p.i(Op::ADDI, t(2), t(1), 0);
  p.halt();
  return p;
}

TEST(Microbenchmark, L1BankConflict) {
  // Two TPs load in the same cycle (c2). Lines 0 and 4 share L1 bank 0 of 4:
  // TP1 waits one cycle. Flat memory: TP0's data come in 3 (L2) + 3 + 100 =
  // 106, TP1's in 107; TP1's addi in 107 and halt in 108: 109 cycles. Lines 0
  // and 1 (banks 0 and 1) do not conflict: both in 106, halts in 107: 108
  // cycles.
  // Shift 6: word 64 * id (line 4 * id); shift 4: word 16 * id (line id).
  const TimingConfig c = config("INTADD 1 4\nBITWISE 1 4\nBLT 1 4\nDRAM flat");
  auto conflict = run(loadAtThreadStride(6), chip(1, 2), c);
  ASSERT_FALSE(conflict.result.fault) << conflict.result.fault->message;
  EXPECT_EQ(conflict.stats().cycles, 109u);
  EXPECT_EQ(conflict.stats().total.l1.bankConflicts, 1u);
  EXPECT_EQ(conflict.stats().total.bankConflictStalls, 1u);
  test::expectCyclesAccountedFor(conflict.stats());
  auto apart = run(loadAtThreadStride(4), chip(1, 2), c);
  EXPECT_EQ(apart.stats().cycles, 108u);
  EXPECT_EQ(apart.stats().total.l1.bankConflicts, 0u);
}

TEST(Microbenchmark, L2BankConflict) {
  // Two TMs of one TP load in c2 (after threadid and slli): L1 misses reach
  // the shared L2 in 3. Lines 0 and 8 share L2 bank 0 of 8: TM0 is served in
  // 3, TM1 in 4 (a conflict). Flat memory: the misses go on after the L2
  // latency, data in 3 + 3 + 100 = 106 and 107; TM1's addi in 107, halt in
  // 108: 109 cycles. Lines 0 and 1 (banks 0 and 1): both in 106, 108 cycles.
  // Shift 7: word 128 * id (line 8 * id); shift 4: word 16 * id.
  const TimingConfig c = config("DRAM flat");
  auto conflict = run(loadAtThreadStride(7), chip(2, 1), c);
  ASSERT_FALSE(conflict.result.fault) << conflict.result.fault->message;
  EXPECT_EQ(conflict.stats().cycles, 109u);
  EXPECT_EQ(conflict.stats().l2[0].bankConflicts, 1u);
  EXPECT_EQ(conflict.stats().total.l1.bankConflicts, 0u); // separate L1s
  auto apart = run(loadAtThreadStride(4), chip(2, 1), c);
  EXPECT_EQ(apart.stats().cycles, 108u);
  EXPECT_EQ(apart.stats().l2[0].bankConflicts, 0u);
  // With 16 L2 banks lines 0 and 8 no longer conflict; lines 0 and 4 do not
  // with the default 8 banks, and do with 4.
  EXPECT_EQ(run(loadAtThreadStride(7), chip(2, 1),
                config("DRAM flat\nL2 3 131072 16 4"))
                .stats()
                .cycles,
            108u);
  EXPECT_EQ(run(loadAtThreadStride(6), chip(2, 1), c).stats().cycles, 108u);
  EXPECT_EQ(run(loadAtThreadStride(6), chip(2, 1),
                config("DRAM flat\nL2 3 131072 4 4"))
                .stats()
                .cycles,
            109u);
}

TEST(Microbenchmark, L2PerGroupOfTms) {
  // Four TMs of one TP load word 0 in c0: each L1 misses; in 1 the requests
  // reach their L2 (TM m uses L2 m / ceil(TMs / L2s)). One L2: the first
  // request misses, the other three wait for its line (hits under miss), one
  // DRAM read. Two L2s (TMs 0-1, 2-3): one miss and one hit under miss each,
  // two DRAM reads. Three L2s: still ceil(4/3) = 2 TMs per L2, the third
  // unused. Flat memory: data in 1 + 3 + 100 = 104 for all; addi in 104, halt
  // in 105: 106 cycles every time.
  ProgramBuilder p;
  p.i(Op::LDG, t(1), zero, 0);
  p.i(Op::ADDI, t(2), t(1), 0);
  p.halt();
  const TimingConfig c = config("DRAM flat");
  for (uint32_t l2s : {1u, 2u, 3u}) {
    sim::ChipConfig ch = chip(4, 1);
    ch.numL2s = l2s;
    auto r = run(p, ch, c);
    ASSERT_FALSE(r.result.fault) << r.result.fault->message;
    const TimingStats &s = r.stats();
    EXPECT_EQ(s.cycles, 106u) << l2s;
    ASSERT_EQ(s.l2.size(), l2s);
    const uint64_t perL2 = l2s == 1 ? 4 : 2;
    for (uint32_t k = 0; k < l2s; ++k) {
      const uint64_t want = k < 2 ? perL2 : 0;
      EXPECT_EQ(s.l2[k].accesses, l2s == 1 ? 4u : want) << l2s << " " << k;
      EXPECT_EQ(s.l2[k].misses, (l2s == 1 || k < 2) ? 1u : 0u) << l2s << k;
      EXPECT_EQ(s.l2[k].hitUnderMiss, (l2s == 1 ? 4u : want) - s.l2[k].misses)
          << l2s << k;
    }
    uint64_t reads = 0;
    for (const DramChannelStats &d : s.dram)
      reads += d.reads;
    EXPECT_EQ(reads, l2s == 1 ? 1u : 2u);
  }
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
