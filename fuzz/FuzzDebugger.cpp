// trax-sim --debug's command language: the input is a debugger script (one command per line),
// run as a session on fuzz/data/debug-target.elf (a 1x2 chip, built with -g), so that the
// parser's output reaches what the commands do: breakpoints, stepping, frames, DWARF locals,
// examine and watchpoints. The program is fixed; only the commands are fuzzed.
#include "trax/debugger/ProgramInfo.h"
#include "trax/debugger/Session.h"
#include "trax/sim/Machine.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>

#ifndef TRAX_FUZZ_DEBUG_PROGRAM
#error "TRAX_FUZZ_DEBUG_PROGRAM names the program the sessions debug"
#endif

namespace {

struct Target {
  trax::sim::Program program = trax::sim::loadProgramFile(TRAX_FUZZ_DEBUG_PROGRAM);
  std::unique_ptr<trax::debugger::ProgramInfo> info =
      trax::debugger::ProgramInfo::load(TRAX_FUZZ_DEBUG_PROGRAM);
};

const Target &target() {
  static const Target t;
  return t;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const Target &t = target();
  trax::sim::ChipConfig chip;
  chip.tms = 1;
  chip.tps = 2;
  chip.hostThreads = 1;
  chip.globalWords = 1 << 16;
  chip.maxInstructions = 20000; // a script that continues past a loop still ends
  trax::MemoryImage image;
  trax::sim::addFrameBuffer(image, 2, 1, chip.tms, chip.globalWords);
  trax::sim::finishImage(image, chip.globalWords);
  trax::sim::Machine machine(t.program, chip, image);

  std::istringstream in(std::string(reinterpret_cast<const char *>(data), size));
  std::ostream out(nullptr); // the transcript is formatted, then dropped
  trax::debugger::SessionOptions options;
  options.in = &in;
  options.out = &out;
  options.echo = true;
  trax::debugger::Session session(machine, t.program, *t.info, options);
  (void)session.run([](std::string_view) {});
  return 0;
}
