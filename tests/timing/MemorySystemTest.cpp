// The DRAM model and the cache building blocks on their own, with hand-derived
// timings.
#include "trax/timing/Cache.h"
#include "trax/timing/Dram.h"

#include <gtest/gtest.h>

namespace trax::timing {
namespace {

TEST(Dram, DefaultTimingsInCycles) {
  DramModel d(DramConfig{}, 64, 1.0);
  EXPECT_EQ(d.casCycles(), 14u); // 13.75 ns
  EXPECT_EQ(d.rcdCycles(), 14u);
  EXPECT_EQ(d.rpCycles(), 14u);
  EXPECT_EQ(d.burstCycles(), 5u); // 64 bytes at 12.8 GB/s
  EXPECT_EQ(d.controllerCycles(), 60u);
  DramModel fast(DramConfig{}, 64, 2.0); // the same nanoseconds at 2 GHz
  EXPECT_EQ(fast.casCycles(), 28u);
  EXPECT_EQ(fast.burstCycles(), 10u);
}

TEST(Dram, RowHitEmptyAndConflict) {
  DramConfig c; // 4 channels, 8 banks, 4 KiB rows: 64 lines per row
  DramModel d(c, 64, 1.0);
  // Line 0: channel 0, bank 0, row 0, closed: activate at 60, column command at
  // 60 + 14 = 74, data from 74 + 14 = 88 for 5 cycles.
  EXPECT_EQ(d.read(0, 0), 93u);
  // Line 4: channel 0, the same row: a row hit. The bank takes the next column
  // command one burst after the last (74 + 5 = 79, later than 10 + 60): data
  // from 79 + 14 = 93, when the bus is free again: done at 98.
  EXPECT_EQ(d.read(4, 10), 98u);
  // Line 4 * 64 * 8 = 2048: channel 0, bank 0, row 1: a conflict. Arrives 1000:
  // 1060 + 14 + 14 + 14 = 1102, data at 1107.
  EXPECT_EQ(d.read(2048, 1000), 1107u);
  // Line 1: channel 1, idle: 2000 + 93.
  EXPECT_EQ(d.read(1, 2000), 2093u);
  const auto &ch = d.channels();
  EXPECT_EQ(ch[0].reads, 3u);
  EXPECT_EQ(ch[0].rowHits, 1u);
  EXPECT_EQ(ch[0].rowEmpty, 1u);
  EXPECT_EQ(ch[0].rowConflicts, 1u);
  EXPECT_EQ(ch[1].rowEmpty, 1u);
  EXPECT_EQ(ch[0].readLatencySum, 93u + 88u + 107u);
}

TEST(Dram, BandwidthLimitsAStream) {
  // 40 reads of consecutive lines arriving together: 10 per channel, one burst
  // (5 cycles) after another on each channel's bus, all row hits after the
  // first.
  DramModel d(DramConfig{}, 64, 1.0);
  uint64_t last = 0;
  for (uint32_t line = 0; line < 40; ++line)
    last = std::max(last, d.read(line, 0));
  // First: 93; then each next one on the same channel one burst later (column
  // commands to the open row pipeline, tCCD = one burst).
  EXPECT_EQ(last, 93u + 9 * 5);
}

TEST(Dram, CalibratedLatenciesAndPeakBandwidth) {
  // The defaults are DDR3-1600 11-11-11 (JEDEC speed bin DDR3-1600K: tCK 1.25
  // ns, CL = tRCD = tRP = 11 tCK = 13.75 ns, BL8), a 64-bit channel at 1600
  // MT/s (12.8 GB/s), four channels, plus our 60 ns controller and
  // interconnect. At 1 GHz an idle read of a line takes, to its last byte:
  DramModel d(DramConfig{}, 64, 1.0);
  EXPECT_EQ(d.read(0, 0), 60u + 14 + 14 + 5); // closed row: tRCD + CL + burst
  EXPECT_EQ(d.read(4, 1000), 1000u + 60 + 14 + 5); // open-row hit: CL + burst
  EXPECT_EQ(d.read(4 * 64 * 8, 2000),
            2000u + 60 + 14 + 14 + 14 + 5); // row conflict: tRP + tRCD + CL
  // Peak bandwidth: 4000 consecutive lines (1000 per channel, crossing rows
  // and banks) requested at once come back one burst apart on every channel
  // after the first: 4000 x 64 bytes in 1000 bursts of 5 cycles = 51.2 bytes
  // per cycle = 4 x 12.8 GB/s at 1 GHz.
  DramModel s(DramConfig{}, 64, 1.0);
  uint64_t first = ~0ull, last = 0;
  for (uint32_t line = 0; line < 4000; ++line) {
    const uint64_t done = s.read(line, 0);
    first = std::min(first, done);
    last = std::max(last, done);
  }
  EXPECT_EQ(first, 93u);
  EXPECT_EQ(last, 93u + 999 * 5);
  EXPECT_DOUBLE_EQ(4000.0 * 64 / double(last - first + 5), 51.2);
}

TEST(Dram, FlatLatency) {
  DramConfig c;
  c.flat = true;
  c.flatLatency = 100;
  DramModel d(c, 64, 1.0);
  EXPECT_EQ(d.read(0, 5), 105u);
  EXPECT_EQ(d.read(0, 5), 105u); // no queueing in the flat model
}

TEST(Cache, DirectMappedSlotsAndBanks) {
  CacheConfig c{true, 1, 8192, 4, 4};
  CacheTags tags(c);
  EXPECT_EQ(tags.lineAddress(100), 6u);
  EXPECT_EQ(tags.bank(6), 2u);
  CacheTags::Line &slot = tags.slot(6);
  EXPECT_FALSE(CacheTags::holds(slot, 6));
  CacheTags::fill(slot, 6, 10);
  EXPECT_TRUE(CacheTags::holds(tags.slot(6), 6));
  EXPECT_EQ(&tags.slot(6 + 512),
            &slot); // 512 lines: the next capacity's line evicts it
  EXPECT_FALSE(CacheTags::holds(tags.slot(518), 518));
}

TEST(Cache, BankScheduleSerialisesOneLinePerCycle) {
  BankSchedule banks(2);
  CacheStats s;
  EXPECT_EQ(banks.serve(0, 10, 5, s), 5u);
  EXPECT_EQ(banks.serve(0, 12, 5, s), 6u); // another line, same bank: waits
  EXPECT_EQ(banks.serve(0, 12, 5, s), 6u); // the line being read: shares it
  EXPECT_EQ(banks.serve(1, 11, 5, s), 5u); // the other bank is free
  EXPECT_EQ(banks.serve(0, 10, 9, s), 9u); // later, free again
  EXPECT_EQ(s.bankConflicts, 1u);
}

} // namespace
} // namespace trax::timing
