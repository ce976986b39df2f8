// What a cycle-level run measured (docs/timing.md "Statistics"), the human
// summary and the JSON form written by `trax-sim --timing --stats FILE.json`.
#pragma once

#include "trax/isa/Isa.h"
#include "trax/timing/Cache.h"
#include "trax/timing/Dram.h"
#include "trax/timing/TimingConfig.h"

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace trax::timing {

// Thread-cycles of one TM: every TP's every cycle is exactly one of these, so
// issued + stalls + halted = TPs x cycles.
struct TmStats {
  uint64_t issued = 0;
  std::array<uint64_t, isa::NumOps> byOp{};
  // A source (or the destination, write after write) was not ready; by the
  // producing op.
  std::array<uint64_t, isa::NumOps> dependenceStalls{};
  uint64_t memoryStalls = 0; // waiting for a global load's data (L1, L2, DRAM)
  uint64_t bankConflictStalls =
      0; // the L1 bank was taken by another line this cycle
  std::array<uint64_t, NumUnits>
      unitStalls{};         // every unit of the kind was taken
  uint64_t fetchStalls = 0; // the instruction-cache bank had no fetch slot left
  uint64_t syncStalls = 0;  // waiting for an atomic, a barrier or a semaphore
  uint64_t icacheMissStalls = 0; // waiting for an instruction-cache line
  uint64_t haltedCycles = 0;     // after the thread halted (or faulted)
  std::array<uint64_t, NumUnits> unitIssues{};
  CacheStats l1;
  // Instruction caches with a capacity: accesses = issues, misses = line fills,
  // hit under miss = issues that waited for another TP's fill.
  CacheStats icache;
  TmStats &operator+=(const TmStats &o);
  uint64_t stallCycles() const;
};

struct TimingStats {
  uint64_t cycles = 0;
  uint32_t tms = 0, tps = 0;
  double clockGHz = 1;
  uint32_t lineBytes = 64;
  std::vector<TmStats> perTm;
  TmStats total;
  std::vector<CacheStats> l2; // one per L2
  std::vector<DramChannelStats> dram;
  bool dramFlat = false;
  uint64_t atomics = 0,
           atomicQueueCycles = 0; // queueing for the chip-wide atomic unit
  uint64_t barriers = 0;          // barrier releases
  uint64_t epochs = 0;            // parallel steps of the simulator
  uint32_t lookahead = 1;         // cycles per epoch at most
  bool stopped = false;           // --stop-cycle reached before the end
  double hostSeconds = 0;
  unsigned hostThreads = 1;

  double seconds() const { return double(cycles) / (clockGHz * 1e9); }
  double framesPerSecond() const { return cycles ? 1.0 / seconds() : 0; }
  // Bytes moved per second of simulated time at each level.
  double registerFromL1GBps() const;
  double l1FromL2GBps() const;
  double l2FromDramGBps() const;
};

std::string timingSummary(const TimingStats &stats, const TimingConfig &config);
nlohmann::json timingStatsJson(const TimingStats &stats,
                               const TimingConfig &config);

} // namespace trax::timing
