// The default area and energy table (docs/timing.md "Area and energy") applied
// to a run whose issues and memory accesses are counted by hand: the estimates
// are the table's numbers times those counts.
#include "TimingTestUtil.h"

#include <gtest/gtest.h>

namespace trax::timing {
namespace {

using isa::Op;
using isa::Unit;
using sim::ProgramBuilder;
using namespace sim::reg;

TEST(AreaEnergy, DefaultTableTimesTheCounts) {
  // Per thread (2 TMs x 1 TP): 3 fadds, 2 fmuls, a load of word 100 (misses
  // L1; the first TM's request misses L2 and reads DRAM once, the second's
  // finds the line in L2), a store to word 200 (written around the caches:
  // each is one L1 store, one L2 store and one DRAM write), halt.
  ProgramBuilder p;
  for (int k = 0; k < 3; ++k)
    p.r(Op::FADD, t(k), t(4), t(5));
  for (int k = 0; k < 2; ++k)
    p.r(Op::FMUL, t(k + 3), t(4), t(5));
  p.i(Op::LDG, t(6), zero, 100);
  p.store(Op::STG, t(6), zero, 200);
  p.halt();
  auto r = test::run(p, test::chip(2, 1));
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  const TimingStats &s = r.stats();
  ASSERT_EQ(s.total.unitIssues[static_cast<unsigned>(Unit::FPADD)], 6u);
  ASSERT_EQ(s.total.unitIssues[static_cast<unsigned>(Unit::FPMUL)], 4u);
  ASSERT_EQ(s.total.l1.accesses + s.total.l1.stores, 4u);
  ASSERT_EQ(s.l2.size(), 1u);
  ASSERT_EQ(s.l2[0].accesses + s.l2[0].stores, 4u);
  uint64_t reads = 0, writes = 0;
  for (const DramChannelStats &c : s.dram)
    reads += c.reads, writes += c.writes;
  ASSERT_EQ(reads, 1u);
  ASSERT_EQ(writes, 2u);

  const nlohmann::json j = timingStatsJson(s, test::config())["area_energy"];
  const double ns = 1e-9; // one cycle at the default 1 GHz
  // FPADD: 3311 um2 x 2 units x 2 TMs; 6 issues x 0.719 mW x 1 ns.
  EXPECT_DOUBLE_EQ(j["FPADD"]["area_mm2"].get<double>(), 3311e-6 * 2 * 2);
  EXPECT_DOUBLE_EQ(j["FPADD"]["energy_j"].get<double>(), 6 * 0.719e-3 * ns);
  // FPMUL: 10327 um2 x 1 x 2 TMs; 4 issues x 3.15 mW.
  EXPECT_DOUBLE_EQ(j["FPMUL"]["area_mm2"].get<double>(), 10327e-6 * 2);
  EXPECT_DOUBLE_EQ(j["FPMUL"]["energy_j"].get<double>(), 4 * 3.15e-3 * ns);
  // FPINV: area on the chip, no issues, no energy.
  EXPECT_DOUBLE_EQ(j["FPINV"]["area_mm2"].get<double>(), 57936e-6 * 2);
  EXPECT_DOUBLE_EQ(j["FPINV"]["energy_j"].get<double>(), 0);
  // L1: 1490540 um2 per TM; 4 accesses x 30 mW. L2: one of 23848640 um2; 4
  // accesses x 300 mW.
  EXPECT_DOUBLE_EQ(j["L1"]["area_mm2"].get<double>(), 1.49054 * 2);
  EXPECT_DOUBLE_EQ(j["L1"]["energy_j"].get<double>(), 4 * 30e-3 * ns);
  EXPECT_DOUBLE_EQ(j["L2"]["area_mm2"].get<double>(), 23.84864);
  EXPECT_DOUBLE_EQ(j["L2"]["energy_j"].get<double>(), 4 * 300e-3 * ns);
  // DRAM: off the chip; 3 line accesses x 20 nJ.
  EXPECT_DOUBLE_EQ(j["DRAM"]["area_mm2"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(j["DRAM"]["energy_j"].get<double>(), 3 * 20e-9);
  // The human summary carries the same estimates.
  const std::string summary = timingSummary(s, test::config());
  EXPECT_NE(summary.find(" FPADD 0.013/4.31e-12 "), std::string::npos)
      << summary;
  EXPECT_NE(summary.find(" DRAM 0.000/6e-08; total "), std::string::npos)
      << summary;
}

} // namespace
} // namespace trax::timing
