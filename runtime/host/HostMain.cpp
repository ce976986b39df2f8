// main() of a `trax-cc --host` program: takes trax-sim's image and chip
// options, builds the same global-memory image, runs trax_main on one host
// thread per TRaX thread, writes the frame buffer like trax-sim does.
#include "FrameBufferImage.h"
#include "HostMachine.h"
#include "trax/MemoryImage.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

extern "C" void trax_main();

namespace trax::host {
extern uint32_t *memory;
extern uint32_t memoryWords;
} // namespace trax::host

namespace {

struct HostOptions {
  int width = 128;
  int height = 128;
  std::string output;
  trax::host::MachineOptions machine;
};

// The header and frame buffer, laid out as trax-sim lays them out
// (docs/isa.md).
trax::MemoryImage buildImage(const HostOptions &o) {
  trax::MemoryImage image;
  image.setSlot(TRAX_XRES, o.width);
  image.setSlotFloat(TRAX_INV_XRES, 1.0f / o.width);
  image.setSlotFloat(TRAX_F_XRES, static_cast<float>(o.width));
  image.setSlot(TRAX_YRES, o.height);
  image.setSlotFloat(TRAX_INV_YRES, 1.0f / o.height);
  image.setSlotFloat(TRAX_F_YRES, static_cast<float>(o.height));
  image.setSlot(TRAX_NUM_TMS, o.machine.tms);
  uint32_t fb = image.allocate("frame buffer", 3u * o.width * o.height);
  image.setSlot(TRAX_START_FB, fb);
  image.setSlot(TRAX_END_MEMORY, image.size());
  image.setSlot(TRAX_MEM_SIZE, image.size());
  return image;
}

} // namespace

int main(int argc, char **argv) {
  HostOptions o;
  CLI::App app{"A TRaX program built with trax-cc --host: runs natively, "
               "writes the same image "
               "as trax-sim"};
  app.add_option("--width", o.width, "image width in pixels")
      ->check(CLI::Range(1, 16384));
  app.add_option("--height", o.height, "image height in pixels")
      ->check(CLI::Range(1, 16384));
  app.add_option("-o,--output", o.output,
                 "write the frame buffer to this image (PNG, EXR, PPM...)");
  app.add_option("--tms", o.machine.tms, "TMs (as trax-sim)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--tps", o.machine.tps, "thread processors per TM")
      ->check(CLI::Range(1, 1024));
  app.add_option("--tms-per-l2", o.machine.tmsPerL2, "TMs per L2")
      ->check(CLI::Range(1, 1024));
  app.add_option("--num-globals", o.machine.numGlobals, "global registers")
      ->check(CLI::Range(1, 1024));
  app.add_option("--seed", o.machine.seed, "trax_rand seed");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    trax::MemoryImage image = buildImage(o);
    trax::host::memory = image.words().data();
    trax::host::memoryWords = image.size();
    trax::host::runThreads(o.machine, trax_main);
    if (!o.output.empty()) {
      trax::host::writeFrameBuffer(image, o.output);
      std::printf("image: %s (%dx%d)\n", o.output.c_str(), o.width, o.height);
    }
  } catch (const std::exception &e) {
    std::fprintf(stderr, "trax-host: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
