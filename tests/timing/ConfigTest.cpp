// The configuration reader: simtrax's format, TRaX's extra keywords, and clear
// errors.
#include "TimingTestUtil.h"

#include "trax/sim/DemoPrograms.h"
#include "trax/timing/TimingConfig.h"
#include "trax/timing/TimingStats.h"

#include <gtest/gtest.h>

namespace trax::timing {
namespace {

using isa::Unit;

TEST(TimingConfig, DefaultsAreSimtraxs) {
  TimingConfig c;
  // The issue's list of simtrax's defaults: unit, latency, units per TM.
  const std::pair<Unit, std::pair<uint32_t, uint32_t>> simtrax[] = {
      {Unit::FPADD, {2, 2}},   {Unit::FPMIN, {1, 1}},  {Unit::FPCMP, {1, 1}},
      {Unit::INTADD, {1, 1}},  {Unit::FPMUL, {2, 1}},  {Unit::INTMUL, {1, 1}},
      {Unit::FPINV, {16, 1}},  {Unit::CONV, {1, 1}},   {Unit::BLT, {1, 1}},
      {Unit::BITWISE, {1, 1}}, {Unit::DEBUG, {1, 100}}};
  for (const auto &[unit, value] : simtrax) {
    EXPECT_EQ(c.unit(unit).latency, value.first) << isa::unitName(unit);
    EXPECT_EQ(c.unit(unit).count, value.second) << isa::unitName(unit);
  }
  EXPECT_EQ(c.dram.capacityWords, 536870912u);
  EXPECT_TRUE(c.l1.enabled);
  EXPECT_TRUE(c.l2.enabled);
  EXPECT_FALSE(c.dram.flat);
  EXPECT_EQ(c.icache.capacityWords, 0u); // never misses, as simtrax's
  EXPECT_EQ(c.unit(Unit::FPADD).latency, 2u);
  EXPECT_EQ(c.unit(Unit::FPADD).count, 2u);
  EXPECT_EQ(c.unit(Unit::FPMUL).latency, 2u);
  EXPECT_EQ(c.unit(Unit::FPMUL).count, 1u);
  EXPECT_EQ(c.unit(Unit::FPINV).latency, 16u);
  EXPECT_EQ(c.unit(Unit::INTADD).latency, 1u);
  EXPECT_EQ(c.l1.latency, 1u);
  EXPECT_EQ(c.l1.capacityWords, 8192u);
  EXPECT_EQ(c.l1.banks, 4u);
  EXPECT_EQ(c.l1.log2LineWords, 4u);
  EXPECT_EQ(c.l2.latency, 3u);
  EXPECT_EQ(c.l2.capacityWords, 131072u);
  EXPECT_EQ(c.l2.banks, 8u);
  EXPECT_EQ(c.dram.flatLatency, 100u);
  EXPECT_EQ(c.icache.count, 1u);
  EXPECT_EQ(c.icache.banks, 1u);
  EXPECT_EQ(c.icache.fetchesPerBank, 2u);
  EXPECT_EQ(c.clockGHz, 1.0);
  EXPECT_EQ(c.atomicLatency, 4u);
  EXPECT_EQ(c.barrierLatency, 4u);
  EXPECT_EQ(c.minimumSharedLatency(), 4u); // L1 1 + L2 3
  EXPECT_NO_THROW(c.validate());
}

TEST(TimingConfig, ReadsSimtraxFiles) {
  // A file in simtrax's format, area and power columns included (from its 65 nm
  // configs).
  TimingConfig c;
  parseTimingConfig("FPADD 1 4 3311 0.719\n"
                    "FPINV 8 1\n"
                    "DEBUG 1 100\n"
                    "L1 1 8192 8 4 1490540\n"
                    "MEMORY 100 536870912\n"
                    "L2 3 262144 32 4\n"
                    "STREAM 1 1024 0 0\n",
                    "simtrax.config", c);
  EXPECT_EQ(c.unit(Unit::FPADD).latency, 1u);
  EXPECT_EQ(c.unit(Unit::FPADD).count, 4u);
  EXPECT_DOUBLE_EQ(c.unit(Unit::FPADD).areaUm2, 3311);
  EXPECT_DOUBLE_EQ(c.unit(Unit::FPADD).powerMw, 0.719);
  EXPECT_EQ(c.unit(Unit::FPINV).latency, 8u);
  EXPECT_EQ(c.l1.banks, 8u);
  EXPECT_DOUBLE_EQ(c.l1.areaUm2, 1490540);
  EXPECT_EQ(c.l2.capacityWords, 262144u);
  EXPECT_EQ(c.l2.banks, 32u);
  EXPECT_EQ(c.unit(Unit::FPMUL).latency,
            2u); // untouched lines keep the defaults
}

TEST(TimingConfig, ReadsTraxKeywords) {
  TimingConfig c;
  parseTimingConfig("# comment\n"
                    "ICACHE 4 16 2   # course configuration\n"
                    "DRAM 8 16 2048 10 12 14 25.6 30\n"
                    "ATOMIC 4\n"
                    "BARRIER 8\n"
                    "CLOCK 2.5\n"
                    "L2 off\n",
                    "trax.config", c);
  EXPECT_EQ(c.icache.count, 4u);
  EXPECT_EQ(c.icache.banks, 16u);
  EXPECT_EQ(c.dram.channels, 8u);
  EXPECT_EQ(c.dram.banksPerChannel, 16u);
  EXPECT_EQ(c.dram.rowBytes, 2048u);
  EXPECT_DOUBLE_EQ(c.dram.channelGBps, 25.6);
  EXPECT_FALSE(c.dram.flat);
  EXPECT_EQ(c.atomicLatency, 4u);
  EXPECT_EQ(c.barrierLatency, 8u);
  EXPECT_DOUBLE_EQ(c.clockGHz, 2.5);
  EXPECT_FALSE(c.l2.enabled);
  // Lookahead: L1 + memory minimum (1) = 2 beats ATOMIC 4 and BARRIER 8.
  EXPECT_EQ(c.minimumSharedLatency(), 2u);
  parseTimingConfig("DRAM flat\n", "x", c);
  EXPECT_TRUE(c.dram.flat);
  EXPECT_EQ(c.minimumSharedLatency(), 4u); // 1 + 100 against ATOMIC 4
}

void expectError(const std::string &text, const std::string &fragment) {
  TimingConfig c;
  try {
    parseTimingConfig(text, "bad.config", c);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const TimingConfigError &e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message: " << e.what() << "\nexpected: " << fragment;
  }
}

TEST(TimingConfig, ErrorsNameFileLineAndProblem) {
  expectError("FPADD 2 2\nFPMULL 2 1\n",
              "bad.config:2: unknown keyword `FPMULL`");
  expectError("FPADD two 2\n",
              "bad.config:1: `two` is not a non-negative integer");
  expectError("FPADD 0 2\n", "bad.config:1: `0` is out of range");
  expectError("L1 1 8192 4\n", "bad.config:1: expected `L1 latency");
  expectError("L1 1 8192 4 3\n", "L1 and L2 line sizes must match");
  expectError("L2 3 100000 8 4\n",
              "L2 capacity 100000 words must be a power of two");
  expectError("ICACHE 1 0 2\n", "bad.config:1: `0` is out of range");
  expectError("CLOCK -1\n", "not a non-negative number");
  expectError("DRAM 4 8 100 1 1 1 1 1\n",
              "DRAM row size must be a power of two");
}

TEST(TimingConfig, OddFilesGetLocatedErrors) {
  // Missing values, extra values, bad numbers: the line and the problem.
  expectError("# header\n\nFPADD\n", "bad.config:3: expected `UNIT latency");
  expectError("FPADD 2 2 3311 0.719 9\n", "bad.config:1: expected `UNIT");
  expectError("FPADD 2.5 2\n", "bad.config:1: `2.5` is not a non-negative");
  expectError("FPADD -1 2\n", "bad.config:1: `-1` is not a non-negative");
  expectError("FPADD 0x2 2\n", "bad.config:1: `0x2` is not a non-negative");
  expectError("FPADD 99999999999999999999 2\n",
              "bad.config:1: `99999999999999999999` is out of range");
  expectError("FPADD 2 2 x\n",
              "bad.config:1: `x` is not a non-negative number");
  expectError("CLOCK nan\n",
              "bad.config:1: `nan` is not a non-negative number");
  expectError("CLOCK 1e400\n", "bad.config:1: `1e400` is not a non-negative");
  expectError("MEMORY 0\n", "bad.config:1: `0` is out of range");
  expectError("fpadd 2 2\n", "bad.config:1: unknown keyword `fpadd`");
  expectError("L1 off 3\n", "bad.config:1: expected `L1 latency");
  // Values each line's block cannot have are reported at that line too.
  expectError("FPADD 2 2\nCLOCK 0\n",
              "bad.config:2: CLOCK must be between 0.001 and 1000 GHz");
  expectError("\nL2 3 100000 8 4\n",
              "bad.config:2: L2 capacity 100000 words must be a power of two");
  expectError("L1 1 4 4 4\n", "bad.config:1: L1 capacity 4 words");
  expectError("DRAM 4 8 4096 13.75 13.75 13.75 0 60\n",
              "bad.config:1: DRAM timings must be non-negative and the "
              "bandwidth positive");
  expectError("ICACHE 1 1 2 100\n", "bad.config:1: ICACHE capacity 100 words");
  expectError("ICACHE 1024 1024 2\n", "bad.config:1: ICACHE needs");
  // Two lines that disagree: reported at the later one.
  expectError("L1 1 8192 4 4\n# c\nL2 3 131072 8 5\n",
              "bad.config:3: L1 and L2 line sizes must match (2^4 and 2^5");
  // Lines that would be read and then have no effect are errors, not silence.
  expectError("GLOBAL 7\n", "bad.config:1: GLOBAL takes no latency");
  expectError("LOCAL 3 5\n", "bad.config:1: expected `LOCAL latency`");
  expectError("ATOMIC 2 7\n", "bad.config:1: expected `ATOMIC latency`");
  // Both line sizes changed, one line at a time: valid once both are read.
  TimingConfig c;
  EXPECT_NO_THROW(
      parseTimingConfig("L1 1 8192 4 5\nL2 3 131072 8 5\n", "ok.config", c));
  EXPECT_EQ(c.l2.log2LineWords, 5u);
}

// Every parameter of the model, field by field.
void expectSameModel(const TimingConfig &a, const TimingConfig &b) {
  for (unsigned u = 0; u < NumUnits; ++u) {
    const char *name = isa::unitName(static_cast<Unit>(u));
    EXPECT_EQ(a.units[u].latency, b.units[u].latency) << name;
    EXPECT_EQ(a.units[u].count, b.units[u].count) << name;
    EXPECT_DOUBLE_EQ(a.units[u].areaUm2, b.units[u].areaUm2) << name;
    EXPECT_DOUBLE_EQ(a.units[u].powerMw, b.units[u].powerMw) << name;
  }
  for (auto [x, y] : {std::pair{&a.l1, &b.l1}, std::pair{&a.l2, &b.l2}}) {
    EXPECT_EQ(x->enabled, y->enabled);
    EXPECT_EQ(x->latency, y->latency);
    EXPECT_EQ(x->capacityWords, y->capacityWords);
    EXPECT_EQ(x->banks, y->banks);
    EXPECT_EQ(x->log2LineWords, y->log2LineWords);
    EXPECT_DOUBLE_EQ(x->areaUm2, y->areaUm2);
    EXPECT_DOUBLE_EQ(x->powerMw, y->powerMw);
  }
  EXPECT_EQ(a.dram.flat, b.dram.flat);
  EXPECT_EQ(a.dram.flatLatency, b.dram.flatLatency);
  EXPECT_EQ(a.dram.capacityWords, b.dram.capacityWords);
  EXPECT_EQ(a.dram.channels, b.dram.channels);
  EXPECT_EQ(a.dram.banksPerChannel, b.dram.banksPerChannel);
  EXPECT_EQ(a.dram.rowBytes, b.dram.rowBytes);
  EXPECT_DOUBLE_EQ(a.dram.tCasNs, b.dram.tCasNs);
  EXPECT_DOUBLE_EQ(a.dram.tRcdNs, b.dram.tRcdNs);
  EXPECT_DOUBLE_EQ(a.dram.tRpNs, b.dram.tRpNs);
  EXPECT_DOUBLE_EQ(a.dram.channelGBps, b.dram.channelGBps);
  EXPECT_DOUBLE_EQ(a.dram.controllerNs, b.dram.controllerNs);
  EXPECT_DOUBLE_EQ(a.dram.energyNjPerAccess, b.dram.energyNjPerAccess);
  EXPECT_EQ(a.icache.count, b.icache.count);
  EXPECT_EQ(a.icache.banks, b.icache.banks);
  EXPECT_EQ(a.icache.fetchesPerBank, b.icache.fetchesPerBank);
  EXPECT_EQ(a.icache.capacityWords, b.icache.capacityWords);
  EXPECT_EQ(a.icache.log2LineWords, b.icache.log2LineWords);
  EXPECT_EQ(a.icache.missLatency, b.icache.missLatency);
  EXPECT_EQ(a.atomicLatency, b.atomicLatency);
  EXPECT_EQ(a.barrierLatency, b.barrierLatency);
  EXPECT_DOUBLE_EQ(a.clockGHz, b.clockGHz);
}

TEST(TimingConfig, ShippedDefaultFileIsTheBuiltInDefault) {
  const TimingConfig file = loadTimingConfigFile(std::string(TRAX_SOURCE_DIR) +
                                                 "/configs/default.config");
  expectSameModel(file, TimingConfig{});
  EXPECT_NO_THROW(loadTimingConfigFile(std::string(TRAX_SOURCE_DIR) +
                                       "/configs/course.config"));
  EXPECT_TRUE(loadTimingConfigFile(std::string(TRAX_SOURCE_DIR) +
                                   "/configs/flat-memory.config")
                  .dram.flat);
}

TEST(TimingConfig, SimtraxFileAndOursGiveTheSameModel) {
  // simtrax's default chip written as a simtrax user would (its layout: one
  // unit per line, area and power columns on some, a STREAM line, comment
  // blocks, DOS line ends, a decimal without a leading 0, no newline at the
  // end) describes the same chip as configs/default.config in our format:
  // every parameter is equal and a run gives the same cycles and statistics.
  const std::string simtraxStyle =
      "# simtrax-style configuration: unit latency count [area power]\r\n"
      "#\r\n"
      "FPADD 2 2 3311 0.719\r\n"
      "FPMIN 1 1\r\n"
      "FPCMP 1 1\r\n"
      "INTADD 1 1\r\n"
      "FPMUL 2 1 10327 3.15\r\n"
      "INTMUL 1 1\r\n"
      "FPINV 16 1\r\n"
      "CONV 1 1 0 .001\r\n"
      "BLT 1 1\r\n"
      "BITWISE 1 1\r\n"
      "DEBUG 1 100\r\n"
      "\r\n"
      "#   memories: latency capacity-words banks log2-line-words\r\n"
      "L1 1 8192 4 4 1490540\r\n"
      "MEMORY 100 536870912\r\n"
      "STREAM 1 1024 0 0\r\n"
      "L2 3 131072 8 4";
  TimingConfig simtrax;
  parseTimingConfig(simtraxStyle, "simtrax.config", simtrax);
  const TimingConfig ours = loadTimingConfigFile(std::string(TRAX_SOURCE_DIR) +
                                                 "/configs/default.config");
  expectSameModel(simtrax, ours);
  const sim::ProgramBuilder p = sim::mandelbrotProgram(8);
  auto a = test::run(p, test::chip(2, 4), simtrax, 8, 8);
  auto b = test::run(p, test::chip(2, 4), ours, 8, 8);
  ASSERT_FALSE(a.result.fault);
  ASSERT_FALSE(b.result.fault);
  EXPECT_GT(a.stats().cycles, 0u);
  nlohmann::json ja = timingStatsJson(a.stats(), simtrax),
                 jb = timingStatsJson(b.stats(), ours);
  ja.erase("host");
  jb.erase("host");
  EXPECT_EQ(ja, jb);
  // A changed line changes the model (the comparison above can fail).
  parseTimingConfig("FPMUL 3 1\n", "x", simtrax);
  EXPECT_GT(test::run(p, test::chip(2, 4), simtrax, 8, 8).stats().cycles,
            a.stats().cycles);
}

TEST(TimingConfig, AreaAndEnergyFromTheColumns) {
  TimingConfig c;
  parseTimingConfig("FPADD 2 2 3000 0.5\nFPMUL 2 1 0 0\n"
                    "L1 1 8192 4 4 1500000 10\n",
                    "a.config", c);
  TimingStats s;
  s.tms = 4;
  s.tps = 1;
  s.cycles = 1000;
  s.total.unitIssues[static_cast<unsigned>(Unit::FPADD)] = 100;
  s.total.l1.accesses = 50;
  s.l2.resize(1);
  const nlohmann::json j = timingStatsJson(s, c)["area_energy"];
  // FPADD: 3000 um2 x 2 units x 4 TMs = 0.024 mm2; 100 issues x 0.5 mW x 1 ns =
  // 5e-11 J.
  EXPECT_DOUBLE_EQ(j["FPADD"]["area_mm2"].get<double>(), 0.024);
  EXPECT_DOUBLE_EQ(j["FPADD"]["energy_j"].get<double>(), 5e-11);
  // L1: 1.5 mm2 x 4 TMs; 50 accesses x 10 mW x 1 ns.
  EXPECT_DOUBLE_EQ(j["L1"]["area_mm2"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(j["L1"]["energy_j"].get<double>(), 5e-10);
  EXPECT_FALSE(j.contains("FPMUL")); // zero columns: no estimate
}

TEST(TimingConfig, MissingFile) {
  EXPECT_THROW(loadTimingConfigFile("/nonexistent/trax.config"),
               TimingConfigError);
}

} // namespace
} // namespace trax::timing
