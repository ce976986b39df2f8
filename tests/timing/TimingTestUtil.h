// Helpers for cycle-level tests: run a builder program on a small chip in
// timing mode.
#pragma once

#include "trax/sim/ProgramBuilder.h"
#include "trax/timing/TimingMachine.h"

#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace trax::timing::test {

struct Run {
  std::unique_ptr<TimingMachine> machine;
  TimingResult result;
  std::string output;
  uint32_t frameBuffer = 0; // word address
  const TimingStats &stats() const { return result.stats; }
  uint32_t reg(unsigned r, uint32_t thread = 0) const {
    return machine->thread(thread).regs[r];
  }
};

inline sim::ChipConfig chip(uint32_t tms = 1, uint32_t tps = 1,
                            unsigned hostThreads = 1) {
  sim::ChipConfig c;
  c.tms = tms;
  c.tps = tps;
  c.globalWords = 1 << 20;
  c.hostThreads = hostThreads;
  return c;
}

// The default configuration with `lines` (config-file syntax) applied.
inline TimingConfig config(const std::string &lines = "") {
  TimingConfig c;
  parseTimingConfig(lines, "test.config", c);
  return c;
}

inline Run run(const sim::ProgramBuilder &b,
               const sim::ChipConfig &chipConfig = chip(),
               const TimingConfig &timing = config(), uint32_t width = 4,
               uint32_t height = 4, const TimingOptions &options = {}) {
  Run r;
  sim::Program p = b.program("test.elf");
  MemoryImage image;
  sim::addFrameBuffer(image, width, height, chipConfig.tms);
  sim::finishImage(image, chipConfig.globalWords);
  r.frameBuffer = image.slot(TRAX_START_FB);
  r.machine = std::make_unique<TimingMachine>(p, chipConfig, timing, image);
  r.result =
      r.machine->run([&](std::string_view s) { r.output += s; }, options);
  return r;
}

// Every TP's every cycle is exactly one of: an issue, a stall of some kind,
// halted.
inline void expectCyclesAccountedFor(const TimingStats &s) {
  EXPECT_EQ(s.total.issued + s.total.stallCycles() + s.total.haltedCycles,
            uint64_t(s.tms) * s.tps * s.cycles);
}

} // namespace trax::timing::test
