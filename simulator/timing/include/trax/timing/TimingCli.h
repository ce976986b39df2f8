// trax-sim's cycle-level mode (`--timing`): its options and the run, kept
// beside the model so that trax-sim's own files only declare them and hand
// over.
#pragma once

#include "trax/MemoryImage.h"
#include "trax/sim/InstructionObserver.h"
#include "trax/sim/Machine.h"
#include "trax/timing/PcProfile.h"
#include "trax/timing/TimingConfig.h"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace trax::timing {

struct TimingCliOptions {
  bool enabled = false;
  std::string configFile;
  bool l1Off = false, l2Off = false, flatDram = false;
  std::optional<uint32_t> numIcaches, icacheBanks;
  std::optional<double> clockGHz;
  uint64_t stopCycle = 0;
  uint64_t maxCycles = 0;        // 0: none
  std::string progress = "auto"; // auto (when stderr is a terminal), on, off
  // --timing, or a configuration file or --max-cycles (which only the
  // cycle-level mode reads).
  bool active() const { return enabled || !configFile.empty() || maxCycles; }
};

// Declares --timing, --config-file, --l1-off, --l2-off, --disable-usimm,
// --num-icaches,
// --num-icache-banks, --clock-ghz, --stop-cycle and --progress.
void addTimingOptions(CLI::App &app, TimingCliOptions &options);

// The configuration the options describe (the file, then the switches); throws
// TimingConfigError.
TimingConfig timingConfigFrom(const TimingCliOptions &options);

struct TimingRunFiles {
  std::string programName;
  std::string statsFile; // JSON, when not empty
  bool quiet = false;    // no summary on stderr
  // Called with the frame buffer's words after a successful run.
  std::function<void(const std::vector<uint32_t> &frameBuffer)> writeImage;
  uint32_t frameBufferWords = 0;
  // Optional hooks of the profiler (TimingOptions::profile and ::observer).
  PcProfile *profile = nullptr;
  sim::InstructionObserver *observer = nullptr;
};

// Runs the program on the cycle-level model; returns trax-sim's exit status (0,
// or 1 when the program faulted). Program output goes to stdout, the summary
// and progress to stderr.
int runTimingMode(const sim::Program &program, const sim::ChipConfig &chip,
                  const MemoryImage &image, const TimingCliOptions &options,
                  const TimingRunFiles &files);

} // namespace trax::timing
