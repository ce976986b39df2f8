// The cycle-level model's parameters (docs/timing.md "Configuration"):
// functional units, caches, DRAM, synchronisation and the clock. Reads
// simtrax's configuration format plus TRaX's extra keywords in the same
// one-line-per-block style.
#pragma once

#include "trax/isa/Isa.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace trax::timing {

// A malformed configuration; the message names the file, the line and the
// problem.
struct TimingConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr unsigned NumUnits =
    static_cast<unsigned>(isa::Unit::ATOMIC) + 1;

struct UnitConfig {
  uint32_t latency = 1;
  uint32_t count = 1; // pipelined units per TM: issues per cycle per TM
  double areaUm2 = 0; // per unit (optional simtrax columns)
  double powerMw = 0; // per unit when busy
};

struct CacheConfig {
  bool enabled = true;
  uint32_t latency = 1;
  uint32_t capacityWords = 8192;
  uint32_t banks = 4;
  uint32_t log2LineWords = 4;
  double areaUm2 = 0, powerMw = 0;
  uint32_t lineWords() const { return 1u << log2LineWords; }
  uint32_t lines() const { return capacityWords >> log2LineWords; }
};

struct DramConfig {
  bool flat = false;          // --disable-usimm: every access takes flatLatency
  uint32_t flatLatency = 100; // simtrax's MEMORY latency (cycles)
  uint64_t capacityWords = 536870912;
  uint32_t channels = 4;
  uint32_t banksPerChannel = 8;
  uint32_t rowBytes = 4096;
  // DDR3-1600 11-11-11 (13.75 ns) and a 64-bit channel at 1600 MT/s (12.8
  // GB/s).
  double tCasNs = 13.75, tRcdNs = 13.75, tRpNs = 13.75;
  double channelGBps = 12.8;
  double controllerNs =
      60; // request queueing, interconnect and controller, both ways
  // Energy of one line read or written (our estimate, docs/timing.md "Area and
  // energy"); also used with DRAM flat.
  double energyNjPerAccess = 20;
};

struct InstructionCacheConfig {
  uint32_t count = 1; // per TM; TP p fetches from cache p % count
  uint32_t banks = 1; // per cache; word k of .text is in bank k % banks
  uint32_t fetchesPerBank = 2; // fetches per bank per cycle
  // Capacity and line of each cache (direct mapped) and the cycles a miss takes
  // to fill its line (a fixed path, not through the data L2:
  // docs/timing.md). 0 words: the caches never miss (simtrax's, whose caches
  // hold the whole program).
  uint32_t capacityWords = 0;
  uint32_t log2LineWords = 4;
  uint32_t missLatency = 4; // as long as an L1 miss that hits the L2
};

struct TimingConfig {
  std::array<UnitConfig, NumUnits> units;
  // Areas and powers: L1 simtrax's default.config area, the rest our estimates
  // (docs/timing.md "Area and energy").
  CacheConfig l1{true, 1, 8192, 4, 4, 1490540, 30};
  CacheConfig l2{true, 3, 131072, 8, 4, 23848640, 300};
  DramConfig dram;
  InstructionCacheConfig icache;
  // Global-register operations: one served per cycle chip-wide, the result back
  // this many cycles later (a round trip to the chip-wide unit, as long as an
  // L2 hit's: our choice, not simtrax's); barriers: from the last arrival to
  // the release.
  uint32_t atomicLatency = 4;
  uint32_t barrierLatency = 4;
  double clockGHz = 1.0;

  TimingConfig(); // simtrax's defaults

  UnitConfig &unit(isa::Unit u) { return units[static_cast<unsigned>(u)]; }
  const UnitConfig &unit(isa::Unit u) const {
    return units[static_cast<unsigned>(u)];
  }

  // Throws TimingConfigError when the values cannot describe a chip (sizes not
  // powers of two, L1 and L2 line sizes differ, zero counts...).
  void validate() const;
  // Cycles every cross-TM interaction takes at least (the lookahead of the
  // parallel model).
  uint32_t minimumSharedLatency() const;
};

// Applies the lines of `text` to `config` (so a file only needs the lines it
// changes). `name` is used in error messages ("name:line: ...").
void parseTimingConfig(std::string_view text, const std::string &name,
                       TimingConfig &config);
// Reads a file; throws TimingConfigError for a missing or malformed one.
TimingConfig loadTimingConfigFile(const std::string &path);

} // namespace trax::timing
