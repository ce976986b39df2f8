// main() of a `trax-cc --host` program: takes trax-sim's image, chip and scene
// options, builds the same global-memory image with the simulator's own code
// (sim::addFrameBuffer, the scene library, sim::finishImage), runs trax_main on
// one host thread per TRaX thread and writes the frame buffer with trax-sim's
// image writer.
#include "HostMachine.h"
#include "ImageOutput.h"
#include "trax/MemoryImage.h"
#include "trax/sim/Machine.h"
#ifdef TRAX_HOST_WITH_SCENE
#include "trax/scene/SceneMemory.h"
#endif

#include <CLI/CLI.hpp>

#include <sys/mman.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

extern "C" void trax_main();
// The program's .trax.slots mask, defined by `trax-cc --host` (absent in a
// program linked otherwise: then every part the files allow is built).
extern "C" const unsigned long long trax_host_slots_read __attribute__((weak));

namespace trax::host {
extern uint32_t *memory;
extern uint32_t memoryWords;
} // namespace trax::host

namespace {

struct HostOptions {
  uint32_t width = 128;
  uint32_t height = 128;
  std::string output;
  uint64_t globalWords = 536870912; // trax-sim --mem-size
  trax::host::MachineOptions machine;
  // Scene options, spelled as trax-sim spells them.
  std::string model, viewFile, lightFile;
  int rayDepth = 1, numSamples = 1;
  float epsilon = 1e-4f, farValue = 1000.f;
  std::vector<float> background = {1.f, 1.f, 1.f};
  bool noScene = false;
};

void addOptions(CLI::App &app, HostOptions &o) {
  app.add_option("-o,--output", o.output,
                 "write the frame buffer to this image (PNG, EXR, PPM...)");
  app.add_option("--width", o.width, "image width in pixels")
      ->check(CLI::Range(1u, 16384u));
  app.add_option("--height", o.height, "image height in pixels")
      ->check(CLI::Range(1u, 16384u));
  app.add_option("--tms,--num-TMs,--num-cores", o.machine.tms,
                 "TMs (as trax-sim)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--tps,--num-thread-procs", o.machine.tps,
                 "thread processors per TM")
      ->check(CLI::Range(1, 1024));
  app.add_option("--num-l2s", o.machine.numL2s, "L2 caches (for l2id)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--num-globals", o.machine.numGlobals,
                 "global registers (and semaphores)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--mem-size", o.globalWords, "global memory capacity in words")
      ->check(CLI::Range(uint64_t(64), uint64_t(0x40000000)));
  app.add_option("--seed", o.machine.seed,
                 "seed of every thread's rand generator");
  const char *group = "Scene";
  app.add_option("--model", o.model, "scene model (.obj)")->group(group);
  app.add_option("--view-file", o.viewFile, "camera (.view)")->group(group);
  app.add_option("--light-file", o.lightFile, "point light position: x y z")
      ->group(group);
  app.add_option("--ray-depth", o.rayDepth, "RAY_DEPTH header slot")
      ->group(group);
  app.add_option("--num-samples", o.numSamples, "NUM_SAMPLES header slot")
      ->group(group);
  app.add_option("--epsilon", o.epsilon, "EPSILON header slot")->group(group);
  app.add_option("--far-value", o.farValue, "camera far distance")
      ->group(group);
  app.add_option("--background", o.background, "background colour r g b")
      ->expected(3)
      ->group(group);
  app.add_flag("--no-scene", o.noScene,
               "ignore --model, --view-file and --light-file")
      ->group(group);
}

trax::MemoryImage buildImage(const HostOptions &o) {
  trax::MemoryImage image;
  trax::sim::addFrameBuffer(image, o.width, o.height, o.machine.tms);
#ifdef TRAX_HOST_WITH_SCENE
  trax::scene::SceneOptions s;
  if (!o.noScene) {
    if (!o.model.empty())
      s.model = o.model;
    if (!o.viewFile.empty())
      s.viewFile = o.viewFile;
    if (!o.lightFile.empty())
      s.lightFile = o.lightFile;
  }
  s.width = static_cast<int>(o.width);
  s.height = static_cast<int>(o.height);
  s.rayDepth = o.rayDepth;
  s.numSamples = o.numSamples;
  s.epsilon = o.epsilon;
  s.farValue = o.farValue;
  s.background = {o.background[0], o.background[1], o.background[2]};
  s.numTMs = o.machine.tms;
  s.numThreads = o.machine.tms * o.machine.tps;
  s.memoryWords = o.globalWords;
  // The parts trax-sim builds for this program, at the same addresses.
  if (&trax_host_slots_read != nullptr)
    s.slotsRead = trax_host_slots_read;
  trax::scene::addSceneParts(s, image);
#else
  if (!o.model.empty() || !o.viewFile.empty() || !o.lightFile.empty())
    throw std::runtime_error(
        "this host runtime was built without the scene library");
#endif
  trax::sim::finishImage(image, o.globalWords);
  return image;
}

} // namespace

int main(int argc, char **argv) {
  HostOptions o;
  CLI::App app{"A TRaX program built with trax-cc --host: runs natively on one "
               "host thread per "
               "TRaX thread and writes the same image as trax-sim"};
  addOptions(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    trax::MemoryImage image = buildImage(o);
    if (image.size() > o.globalWords)
      throw std::runtime_error("the scene needs " +
                               std::to_string(image.size()) +
                               " words of global memory; --mem-size is " +
                               std::to_string(o.globalWords));
    // Global memory as on the chip: --mem-size words, touched pages only.
    size_t bytes = o.globalWords * 4;
    void *memory = mmap(nullptr, bytes, PROT_READ | PROT_WRITE,
                        MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (memory == MAP_FAILED)
      throw std::runtime_error("cannot reserve " + std::to_string(bytes) +
                               " bytes of global memory");
    std::memcpy(memory, image.words().data(), image.size() * 4);
    trax::host::memory = static_cast<uint32_t *>(memory);
    trax::host::memoryWords = static_cast<uint32_t>(o.globalWords);
    trax::host::runThreads(o.machine, trax_main);
    if (!o.output.empty()) {
      uint32_t fb = image.slot(TRAX_START_FB);
      std::vector<float> rgb(size_t(o.width) * o.height * 3);
      std::memcpy(rgb.data(), trax::host::memory + fb, rgb.size() * 4);
      trax::simtool::writeImage(o.output, o.width, o.height, rgb);
    }
  } catch (const std::exception &e) {
    std::fprintf(stderr, "trax-host: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
