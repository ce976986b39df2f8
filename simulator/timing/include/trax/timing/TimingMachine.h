// The cycle-level TRaX chip (docs/timing.md): TMs of in-order, single-issue TPs
// with a register scoreboard, shared pipelined functional units per TM, banked
// instruction caches, an L1 per TM, an L2 per group of TMs, DRAM,
// global-register atomics and barriers. Instructions execute through the
// functional simulator's step() (one definition of each instruction's
// semantics); this model only decides in which cycle each one issues.
#pragma once

#include "trax/MemoryImage.h"
#include "trax/sim/InstructionObserver.h"
#include "trax/sim/Machine.h"
#include "trax/sim/Thread.h"
#include "trax/timing/PcProfile.h"
#include "trax/timing/TimingConfig.h"
#include "trax/timing/TimingStats.h"

#include <functional>
#include <memory>
#include <optional>

namespace trax::timing {

struct TimingOptions {
  uint64_t stopCycle =
      0; // 0: run to the end; else stop after cycle N - 1 (not a fault)
  // 0: no limit; else a run that has not finished after cycle N - 1 ends with
  // a sim::FaultKind::CycleLimit report naming every thread's place.
  uint64_t maxCycles = 0;
  // Called from the simulating thread now and then with the cycle and
  // instructions so far.
  std::function<void(uint64_t cycle, uint64_t instructions)> progress;
  // Optional per-instruction accounting (PcProfile.h), filled by run().
  PcProfile *profile = nullptr;
  // Optional: told about every issue, with lane = the TM's index (begin() gets
  // the TM count) and cycle = the issue cycle; calls for one TM never overlap.
  sim::InstructionObserver *observer = nullptr;
};

struct TimingResult {
  std::optional<sim::FaultReport> fault;
  TimingStats stats;
};

class TimingMachine {
public:
  // Throws sim::ConfigError (chip) or TimingConfigError (timing) for impossible
  // set-ups.
  TimingMachine(const sim::Program &program, const sim::ChipConfig &chip,
                const TimingConfig &config, const MemoryImage &image);
  ~TimingMachine();
  TimingMachine(const TimingMachine &) = delete;
  TimingMachine &operator=(const TimingMachine &) = delete;

  // Runs until every thread halts, one faults, or options.stopCycle. Program
  // output goes to `sink` in thread-id order at the end of every epoch.
  TimingResult run(const sim::OutputSink &sink,
                   const TimingOptions &options = {});

  uint32_t readGlobal(uint32_t address) const;
  uint32_t numThreads() const;
  const sim::ThreadState &thread(uint32_t id) const;
  uint32_t globalRegister(uint32_t k) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace trax::timing
