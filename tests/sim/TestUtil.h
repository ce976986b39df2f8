// Helpers for simulator tests: run a builder program on a small chip.
#pragma once

#include "trax/sim/Machine.h"
#include "trax/sim/ProgramBuilder.h"

#include <memory>
#include <string>

namespace trax::sim::test {

struct Run {
  std::unique_ptr<Machine> machine;
  RunResult result;
  std::string output;
  const ThreadState &thread(uint32_t k = 0) const { return machine->thread(k); }
  uint32_t reg(unsigned r, uint32_t k = 0) const {
    return machine->thread(k).regs[r];
  }
};

inline ChipConfig smallChip(uint32_t tms = 1, uint32_t tps = 1) {
  ChipConfig c;
  c.tms = tms;
  c.tps = tps;
  c.globalWords = 1 << 16;
  c.hostThreads = 1;
  return c;
}

inline Run runProgram(const ProgramBuilder &b, ChipConfig chip = smallChip(),
                      uint32_t width = 4, uint32_t height = 4) {
  Run r;
  Program p = b.program("test.elf");
  MemoryImage image;
  addFrameBuffer(image, width, height, chip.tms);
  finishImage(image, chip.globalWords);
  r.machine = std::make_unique<Machine>(p, chip, image);
  r.result = r.machine->run([&](std::string_view s) { r.output += s; });
  return r;
}

} // namespace trax::sim::test
