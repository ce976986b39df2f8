// A one-line progress bar for long cycle-level runs: simulated cycles,
// instructions, host speed and an estimate of the time left. trax-sim shows it
// only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>

namespace trax::timing {

class ProgressBar {
public:
  explicit ProgressBar(std::FILE *out);
  // fractionDone in [0, 1], or 0 when unknown (then no estimate is shown).
  void update(uint64_t cycle, uint64_t instructions, double fractionDone);
  // Clears the line.
  void finish();

private:
  std::FILE *out_;
  std::chrono::steady_clock::time_point start_;
  bool drawn_ = false;
};

} // namespace trax::timing
