// The configuration reader: simtrax's format, TRaX's extra keywords, and clear
// errors.
#include "trax/timing/TimingConfig.h"
#include "trax/timing/TimingStats.h"

#include <gtest/gtest.h>

namespace trax::timing {
namespace {

using isa::Unit;

TEST(TimingConfig, DefaultsAreSimtraxs) {
  TimingConfig c;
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

TEST(TimingConfig, ShippedDefaultFileIsTheBuiltInDefault) {
  const TimingConfig file = loadTimingConfigFile(std::string(TRAX_SOURCE_DIR) +
                                                 "/configs/default.config");
  const TimingConfig builtIn;
  for (unsigned u = 0; u < NumUnits; ++u) {
    EXPECT_EQ(file.units[u].latency, builtIn.units[u].latency) << u;
    EXPECT_EQ(file.units[u].count, builtIn.units[u].count) << u;
    EXPECT_DOUBLE_EQ(file.units[u].areaUm2, builtIn.units[u].areaUm2) << u;
    EXPECT_DOUBLE_EQ(file.units[u].powerMw, builtIn.units[u].powerMw) << u;
  }
  for (auto [a, b] :
       {std::pair{&file.l1, &builtIn.l1}, std::pair{&file.l2, &builtIn.l2}}) {
    EXPECT_EQ(a->latency, b->latency);
    EXPECT_EQ(a->capacityWords, b->capacityWords);
    EXPECT_EQ(a->banks, b->banks);
    EXPECT_EQ(a->log2LineWords, b->log2LineWords);
    EXPECT_DOUBLE_EQ(a->areaUm2, b->areaUm2);
    EXPECT_DOUBLE_EQ(a->powerMw, b->powerMw);
  }
  EXPECT_DOUBLE_EQ(file.dram.energyNjPerAccess, builtIn.dram.energyNjPerAccess);
  EXPECT_EQ(file.dram.flat, builtIn.dram.flat);
  EXPECT_EQ(file.dram.flatLatency, builtIn.dram.flatLatency);
  EXPECT_EQ(file.dram.channels, builtIn.dram.channels);
  EXPECT_EQ(file.dram.banksPerChannel, builtIn.dram.banksPerChannel);
  EXPECT_EQ(file.dram.rowBytes, builtIn.dram.rowBytes);
  EXPECT_DOUBLE_EQ(file.dram.tCasNs, builtIn.dram.tCasNs);
  EXPECT_DOUBLE_EQ(file.dram.channelGBps, builtIn.dram.channelGBps);
  EXPECT_DOUBLE_EQ(file.dram.controllerNs, builtIn.dram.controllerNs);
  EXPECT_EQ(file.icache.count, builtIn.icache.count);
  EXPECT_EQ(file.icache.banks, builtIn.icache.banks);
  EXPECT_EQ(file.icache.fetchesPerBank, builtIn.icache.fetchesPerBank);
  EXPECT_EQ(file.atomicLatency, builtIn.atomicLatency);
  EXPECT_EQ(file.barrierLatency, builtIn.barrierLatency);
  EXPECT_DOUBLE_EQ(file.clockGHz, builtIn.clockGHz);
  EXPECT_NO_THROW(loadTimingConfigFile(std::string(TRAX_SOURCE_DIR) +
                                       "/configs/course.config"));
  EXPECT_TRUE(loadTimingConfigFile(std::string(TRAX_SOURCE_DIR) +
                                   "/configs/flat-memory.config")
                  .dram.flat);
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
