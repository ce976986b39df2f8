// trax-sim's command line: the input is split at NUL and newline bytes into arguments, parsed
// by the options trax-sim declares (its own, the scene's and --timing's), then checked the way
// trax-sim checks them before a run: the timing switches and a chip built from the options for
// a one-instruction program. Files named by the arguments are not read (a fuzzer could name
// /dev/zero); the readers of those files have their own targets.
#include "Options.h"

#include "trax/sim/Machine.h"
#include "trax/sim/ProgramBuilder.h"
#include "trax/timing/TimingConfig.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

using namespace trax;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  std::vector<std::string> args{"trax-sim"};
  std::string current;
  for (size_t k = 0; k < size; ++k) {
    char c = static_cast<char>(data[k]);
    if (c == '\0' || c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty())
    args.push_back(current);
  if (args.size() > 64)
    return 0;
  std::vector<char *> argv;
  for (auto &a : args)
    argv.push_back(a.data());

  CLI::App app{"trax-sim"};
  simtool::Options options;
  simtool::addOptions(app, options);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError &) {
    return 0;
  }
  try {
    if (options.timing.configFile.empty())
      (void)timing::timingConfigFrom(options.timing);
  } catch (const timing::TimingConfigError &) {
  }
  // The chip check allocates the local stores lazily, but the thread states for real.
  if (uint64_t(options.chip.tms) * options.chip.tps > 4096)
    return 0;
  try {
    sim::ProgramBuilder builder;
    builder.halt();
    sim::Program program = builder.program("fuzz.elf");
    MemoryImage image;
    sim::addFrameBuffer(image, options.width, options.height, options.chip.tms,
                        options.chip.globalWords);
    sim::finishImage(image, options.chip.globalWords);
    options.chip.hostThreads = 1;
    sim::Machine machine(program, options.chip, image);
  } catch (const sim::ConfigError &) {
  }
  return 0;
}
