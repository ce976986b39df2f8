// Optional per-instruction accounting of the cycle-level model (the profiler's
// hook, issue #9): for every word of .text, how many instructions issued from
// it and how many stall cycles came before those issues, by cause.
//
// Attach one with TimingOptions::profile (or TimingRunFiles::profile through
// trax-sim's --timing run). When none is attached the engine runs a copy of its
// issue loop compiled without the accounting, so it costs nothing. When one is
// attached each TM counts into its own array (no host-thread sharing) and the
// arrays are added into `pcs` at the end of the run, so the result is the same
// for any number of host threads.
//
// Charging rule: a TP's stall cycles are charged to the instruction it issues
// after the stall (the one that was waiting), under the cause the statistics
// give them (docs/timing.md "Statistics"); the cause is the first check that
// failed in each cycle. So for every pc, issued + stall cycles is the number
// of thread-cycles from the TP's previous issue up to and including this one,
// summed over its issues. Two consequences: a TP waiting for an atomic, a
// barrier or a semaphore (`Sync`) has those cycles charged to the instruction
// after the atomic or barrier, and a branch's BLT latency above 1 is charged
// (as `Dependence`) to the branch target. A run that ends with a TP still
// stalled (--stop-cycle, a deadlock, a fault elsewhere) charges the open stall
// to the instruction the TP was trying to issue. Cycles after a TP halted are
// nobody's and are not in the profile. Summed over all pcs, issued and each
// cause equal TimingStats::total's counts (tests/timing/PcProfileTest.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace trax::timing {

// Why a TP did not issue. New causes may be appended (never renumbered):
// iterate to NumStallCauses and name them with stallCauseName().
enum class StallCause : uint8_t {
  Dependence,   // a source or the destination register was not ready
  Memory,       // ... and its producer was a global load (L1, L2, DRAM)
  BankConflict, // the L1 bank was reading another line this cycle
  Unit,         // every functional unit of the instruction's kind was taken
  Fetch,        // the instruction-cache bank had no fetch slot left
  Sync,         // waiting for an atomic's result, a barrier or a semaphore
  IcacheMiss,   // the instruction's cache line was being filled
};
inline constexpr unsigned NumStallCauses = 7;

// Short lower-case names ("dependence", "memory", "l1-bank", "unit", "fetch",
// "sync", "icache-miss"), stable: reports and files may use them as keys.
inline const char *stallCauseName(StallCause cause) {
  static constexpr const char *names[NumStallCauses] = {
      "dependence", "memory", "l1-bank",    "unit",
      "fetch",      "sync",   "icache-miss"};
  const unsigned k = static_cast<unsigned>(cause);
  return k < NumStallCauses ? names[k] : "unknown";
}

struct PcCounters {
  uint64_t issued = 0; // instructions issued from this word
  std::array<uint64_t, NumStallCauses> stalls{}; // cycles, by StallCause

  uint64_t stallCycles() const {
    uint64_t n = 0;
    for (uint64_t c : stalls)
      n += c;
    return n;
  }
  uint64_t stall(StallCause c) const {
    return stalls[static_cast<unsigned>(c)];
  }
  PcCounters &operator+=(const PcCounters &o) {
    issued += o.issued;
    for (unsigned k = 0; k < NumStallCauses; ++k)
      stalls[k] += o.stalls[k];
    return *this;
  }
};

struct PcProfile {
  // One entry per .text word (index = decoded index = (pc - text base) / 4)
  // and a last one for the word just past .text (where a thread that runs
  // off the end faults): .text's words + 1 entries, resized and overwritten by
  // TimingMachine::run.
  std::vector<PcCounters> pcs;
  uint64_t cycles = 0; // the run's cycles (TimingStats::cycles)
};

} // namespace trax::timing
