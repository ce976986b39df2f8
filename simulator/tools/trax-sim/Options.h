// trax-sim's command line, in one place so that other components (scene
// loading) can add their options and memory-image parts cleanly.
#pragma once

#include "trax/MemoryImage.h"
#include "trax/sim/Machine.h"
#include "trax/timing/TimingCli.h"

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace trax::simtool {

struct Options {
  std::string program;
  std::string output;    // -o: image file, format by extension
  std::string statsFile; // --stats: JSON
  uint32_t width = 128, height = 128;
  sim::ChipConfig chip;
  bool disassemble = false;
  bool quiet = false;
  bool debug = false;      // --debug: the debugger's prompt (docs/debugger.md)
  std::string debugScript; // --debug-script FILE: its commands (implies --debug)
  uint32_t debugThread = 0; // --debug-thread N: the thread debugged first
  timing::TimingCliOptions
      timing; // --timing and its options (simulator/timing/cli)
  bool explainLayout =
      false; // --explain-layout (SceneCli.cpp): print the parts, then exit
  // Called in order after the frame buffer is allocated and before END_MEMORY
  // is set; this is where scene parts get built (e.g. by the scene library,
  // from --model etc.).
  std::vector<std::function<void(MemoryImage &, const sim::Program &)>>
      imageParts;
  std::string profileFile; // --profile FILE: the source-level profile (docs/profiler.md)
};

// Declares every option on `app`, storing into `options`.
void addOptions(CLI::App &app, Options &options);

} // namespace trax::simtool
