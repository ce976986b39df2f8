// `--stats FILE.json` of a cycle-level run (docs/timing.md "Statistics"): every
// statistic the issue asks for is in the JSON, under the documented key, with
// the value the run counted (cycles, times and bandwidths at the clock,
// per-TM IPC and issue rate, stall cycles that add up, caches, DRAM, atomics,
// barriers, area and energy, host figures).
#include "TimingTestUtil.h"

#include <gtest/gtest.h>

namespace trax::timing {
namespace {

using isa::Op;
using nlohmann::json;
using sim::ProgramBuilder;
using namespace sim::reg;

// Each thread: load its own line (an L1 miss that goes to DRAM), an fadd that
// waits for it, an fmul that waits for the fadd, a store written around the
// caches, one atomicinc, a barrier, halt: 9 instructions.
ProgramBuilder everyPart() {
  ProgramBuilder p;
  p.r(Op::THREADID, t(0), zero);
  p.i(Op::SLLI, t(0), t(0), 4); // word 16 * id: line id
  p.i(Op::LDG, t(1), t(0), 0);
  p.r(Op::FADD, t(2), t(1), t(1));
  p.r(Op::FMUL, t(3), t(2), t(2));
  p.store(Op::STG, t(3), t(0), 100);
  p.r(Op::GINC, t(4), zero);
  p.op0(Op::BARRIER);
  p.halt();
  return p;
}

void expectKeys(const json &j, std::initializer_list<const char *> keys,
                const std::string &where) {
  for (const char *k : keys)
    EXPECT_TRUE(j.contains(k)) << where << " has no \"" << k << "\"";
}

void expectCacheKeys(const json &c, const std::string &where) {
  expectKeys(c,
             {"accesses", "hits", "hit_under_miss", "misses", "bank_conflicts",
              "stores", "hit_rate"},
             where);
}

TEST(TimingStatsJson, HasEveryStatisticWithTheCountedValues) {
  // 2 TMs x 2 TPs, two L2s (one per TM), a 2 GHz clock.
  sim::ChipConfig chip = test::chip(2, 2);
  chip.numL2s = 2;
  const TimingConfig config = test::config("CLOCK 2");
  auto r = test::run(everyPart(), chip, config);
  ASSERT_FALSE(r.result.fault) << r.result.fault->message;
  const TimingStats &s = r.stats();
  const json j = timingStatsJson(s, config);

  expectKeys(j,
             {"mode", "cycles", "clock_ghz", "frame_seconds",
              "frames_per_second", "stopped", "tms", "tps", "instructions",
              "chip", "per_tm", "l2", "dram", "bandwidth_gbps", "atomics",
              "barriers", "area_energy", "host"},
             "top level");
  EXPECT_EQ(j["mode"], "timing");
  const uint64_t cycles = j["cycles"].get<uint64_t>();
  EXPECT_EQ(cycles, s.cycles);
  EXPECT_GT(cycles, 100u); // a DRAM access at least
  EXPECT_EQ(j["stopped"], false);
  EXPECT_EQ(j["tms"], 2);
  EXPECT_EQ(j["tps"], 2);
  EXPECT_EQ(j["instructions"], 4 * 9);
  // Times at the clock: cycles / 2 GHz.
  EXPECT_DOUBLE_EQ(j["clock_ghz"].get<double>(), 2.0);
  const double seconds = double(cycles) / 2e9;
  EXPECT_DOUBLE_EQ(j["frame_seconds"].get<double>(), seconds);
  EXPECT_DOUBLE_EQ(j["frames_per_second"].get<double>(), 1 / seconds);

  // The chip: IPC, issue rate over all TP-cycles, the mix, stalls.
  const json &c = j["chip"];
  expectKeys(c,
             {"issued", "ipc", "ipc_per_tm", "issue_rate", "instruction_mix",
              "stall_cycles", "units", "l1", "icache"},
             "chip");
  EXPECT_DOUBLE_EQ(c["ipc"].get<double>(), 36.0 / double(cycles));
  EXPECT_DOUBLE_EQ(c["ipc_per_tm"].get<double>(), 36.0 / (2.0 * cycles));
  EXPECT_DOUBLE_EQ(c["issue_rate"].get<double>(), 36.0 / (4.0 * cycles));
  for (const char *op : {"threadid", "slli", "ldg", "fadd", "fmul", "stg",
                         "ginc", "barrier", "halt"})
    EXPECT_EQ(c["instruction_mix"][op], 4) << op;
  const json &st = c["stall_cycles"];
  expectKeys(st,
             {"data_dependence_by_producer", "memory", "l1_bank_conflict",
              "functional_unit_by_unit", "instruction_fetch", "icache_miss",
              "sync", "halted"},
             "stall_cycles");
  // The fmul waits one cycle for each fadd (FPADD latency 2): by producer.
  EXPECT_EQ(st["data_dependence_by_producer"]["fadd"], 4);
  EXPECT_GT(st["memory"].get<uint64_t>(), 4u * 90); // the fadds wait for DRAM
  EXPECT_GT(st["sync"].get<uint64_t>(), 0u);        // atomics and the barrier
  // Every TP-cycle is an issue or exactly one kind of stall or halted.
  uint64_t accounted = c["issued"].get<uint64_t>();
  for (const char *k : {"memory", "l1_bank_conflict", "instruction_fetch",
                        "icache_miss", "sync", "halted"})
    accounted += st[k].get<uint64_t>();
  for (const char *k :
       {"data_dependence_by_producer", "functional_unit_by_unit"})
    for (const auto &[name, v] : st[k].items())
      accounted += v.get<uint64_t>();
  EXPECT_EQ(accounted, 4 * cycles);
  // Every unit, with its utilisation = issues / (units x TMs x cycles).
  for (unsigned u = 0; u < NumUnits; ++u) {
    const char *name = isa::unitName(static_cast<isa::Unit>(u));
    ASSERT_TRUE(c["units"].contains(name)) << name;
    const json &unit = c["units"][name];
    EXPECT_DOUBLE_EQ(unit["utilisation"].get<double>(),
                     unit["issues"].get<double>() /
                         (config.units[u].count * 2.0 * double(cycles)))
        << name;
  }
  EXPECT_EQ(c["units"]["FPADD"]["issues"], 4);
  expectCacheKeys(c["l1"], "chip.l1");
  expectCacheKeys(c["icache"], "chip.icache");
  EXPECT_EQ(c["l1"]["accesses"], 4);
  EXPECT_EQ(c["l1"]["misses"], 4);
  EXPECT_EQ(c["l1"]["stores"], 4);

  // Per TM: issued, IPC and issue rate.
  ASSERT_EQ(j["per_tm"].size(), 2u);
  for (const json &tm : j["per_tm"]) {
    expectKeys(tm, {"issued", "ipc", "issue_rate"}, "per_tm");
    EXPECT_EQ(tm["issued"], 18);
    EXPECT_DOUBLE_EQ(tm["ipc"].get<double>(), 18.0 / double(cycles));
    EXPECT_DOUBLE_EQ(tm["issue_rate"].get<double>(), 18.0 / (2.0 * cycles));
  }

  // One L2 per TM: each sees its TM's 2 misses and 2 stores.
  ASSERT_EQ(j["l2"].size(), 2u);
  for (const json &l2 : j["l2"]) {
    expectCacheKeys(l2, "l2");
    EXPECT_EQ(l2["accesses"], 2);
    EXPECT_EQ(l2["misses"], 2);
    EXPECT_EQ(l2["stores"], 2);
  }

  // DRAM: the banked model, every channel with its statistics.
  EXPECT_EQ(j["dram"]["model"], "banked");
  ASSERT_EQ(j["dram"]["channels"].size(), 4u);
  uint64_t reads = 0, writes = 0;
  for (const json &ch : j["dram"]["channels"]) {
    expectKeys(ch,
               {"reads", "writes", "row_hits", "row_empty", "row_conflicts",
                "average_read_latency", "bus_utilisation"},
               "dram channel");
    reads += ch["reads"].get<uint64_t>();
    writes += ch["writes"].get<uint64_t>();
  }
  EXPECT_EQ(reads, 4u);
  EXPECT_EQ(writes, 4u);

  // Bandwidth in GB/s at the clock: 4 bytes per load into registers, a
  // 64-byte line per L2 access and per DRAM read.
  const json &bw = j["bandwidth_gbps"];
  EXPECT_DOUBLE_EQ(bw["register_from_l1"].get<double>(),
                   4 * 4.0 / seconds / 1e9);
  EXPECT_DOUBLE_EQ(bw["l1_from_l2"].get<double>(), 4 * 64.0 / seconds / 1e9);
  EXPECT_DOUBLE_EQ(bw["l2_from_dram"].get<double>(), 4 * 64.0 / seconds / 1e9);

  EXPECT_EQ(j["atomics"]["operations"], 4);
  EXPECT_TRUE(j["atomics"].contains("queued_cycles"));
  EXPECT_EQ(j["barriers"], 1);
  for (const char *block : {"FPADD", "FPMUL", "L1", "L2", "DRAM"}) {
    ASSERT_TRUE(j["area_energy"].contains(block)) << block;
    expectKeys(j["area_energy"][block], {"area_mm2", "energy_j"}, block);
  }
  expectKeys(j["host"],
             {"seconds", "threads", "epochs", "lookahead_cycles",
              "instructions_per_second"},
             "host");
  EXPECT_EQ(j["host"]["threads"], 1);
}

TEST(TimingStatsJson, FlatDramAndStoppedRun) {
  const TimingConfig config = test::config("DRAM flat");
  TimingOptions stop;
  stop.stopCycle = 50; // before the load's data come back
  auto r = test::run(everyPart(), test::chip(), config, 4, 4, stop);
  ASSERT_FALSE(r.result.fault);
  const json j = timingStatsJson(r.stats(), config);
  EXPECT_EQ(j["dram"]["model"], "flat");
  EXPECT_EQ(j["stopped"], true);
  EXPECT_EQ(j["cycles"], 50);
}

} // namespace
} // namespace trax::timing
