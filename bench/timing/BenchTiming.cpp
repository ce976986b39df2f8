// Speed of the cycle-level model (docs/timing.md "Speed"): ray casts
// (primary and shadow rays) of the Cornell box on 32 TMs x 32 TPs, 4
// instruction caches x 16 banks per TM (simtrax's course configuration), with 1
// and 2 host threads. Two programs: samples/cornell compiled by trax-cc (when
// the build has trax-cc; BVH traversal, Lambert + Phong shading) and the
// builder-made ray caster (RayCastProgram.cpp). Checks that cycles, statistics
// and the image are the same for both thread counts and that the image is the
// functional simulator's. Run: ninja bench-timing (or
// build/bin/trax-bench-timing [width height [config-file|- [host-threads
// [cornell|builder]]]]).
#include "RayCastProgram.h"

#include "trax/scene/SceneMemory.h"
#include "trax/sim/Machine.h"
#include "trax/sim/Program.h"
#include "trax/timing/TimingMachine.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <string>

using namespace trax;

namespace {

MemoryImage cornellImage(uint32_t width, uint32_t height,
                         const sim::ChipConfig &chip,
                         const sim::Program &program) {
  MemoryImage image;
  sim::addFrameBuffer(image, width, height, chip.tms);
  scene::SceneOptions options;
  const std::string dir = std::string(TRAX_SOURCE_DIR) + "/samples/cornell/";
  options.model = dir + "cornell.obj";
  options.viewFile = dir + "cornell.view";
  options.lightFile = dir + "cornell.light";
  options.width = static_cast<int>(width);
  options.height = static_cast<int>(height);
  options.numTMs = static_cast<int>(chip.tms);
  options.numThreads = static_cast<int>(chip.tms * chip.tps);
  options.memoryWords = chip.globalWords;
  options.slotsRead = program.slotMask; // as trax-sim does
  scene::addSceneParts(options, image);
  return image;
}

} // namespace

// Runs `program` on the functional simulator, then on the cycle-level model
// for each host-thread count; prints a row per run. Returns non-zero when an
// image or the statistics disagree.
int runWorkload(const char *title, const sim::Program &program, uint32_t width,
                uint32_t height, const timing::TimingConfig &config,
                const std::vector<unsigned> &threadCounts) {
  sim::ChipConfig chip; // 32 x 32
  const MemoryImage image = cornellImage(width, height, chip, program);
  const uint32_t fb = image.slot(TRAX_START_FB), fbWords = width * height * 3;

  std::vector<uint32_t> reference(fbWords);
  {
    chip.hostThreads = 1;
    sim::Machine functional(program, chip, image);
    sim::RunResult r = functional.run([](std::string_view) {});
    if (r.fault) {
      std::fprintf(stderr, "functional run: %s\n", r.fault->message.c_str());
      return 1;
    }
    for (uint32_t k = 0; k < fbWords; ++k)
      reference[k] = functional.readGlobal(fb + k);
  }
  std::printf("%s, %ux%u, %u TMs x %u TPs, %u icaches x %u banks per TM, %s "
              "DRAM\n",
              title, width, height, chip.tms, chip.tps, config.icache.count,
              config.icache.banks, config.dram.flat ? "flat" : "banked");
  std::printf("%-13s %12s %14s %10s %10s %12s %14s\n", "host threads", "cycles",
              "instructions", "wall s", "CPU s", "M instr/s", "M instr/CPU-s");
  int status = 0;
  std::optional<nlohmann::json> first;
  for (unsigned threads : threadCounts) {
    chip.hostThreads = threads;
    timing::TimingMachine machine(program, chip, config, image);
    const std::clock_t cpu0 = std::clock();
    timing::TimingResult r = machine.run([](std::string_view) {});
    const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    if (r.fault) {
      std::fprintf(stderr, "timing run: %s\n", r.fault->message.c_str());
      return 1;
    }
    const timing::TimingStats &s = r.stats;
    std::printf("%-13u %12llu %14llu %10.3f %10.3f %12.2f %14.2f\n", threads,
                (unsigned long long)s.cycles,
                (unsigned long long)s.total.issued, s.hostSeconds, cpu,
                s.total.issued / s.hostSeconds / 1e6,
                s.total.issued / cpu / 1e6);
    for (uint32_t k = 0; k < fbWords; ++k)
      if (machine.readGlobal(fb + k) != reference[k]) {
        std::fprintf(
            stderr,
            "error: the image differs from the functional simulator's\n");
        status = 1;
        break;
      }
    nlohmann::json j = timing::timingStatsJson(s, config);
    j.erase("host");
    if (!first) {
      first = j;
      std::fputs(timing::timingSummary(s, config).c_str(), stdout);
    } else if (j != *first) {
      std::fprintf(stderr,
                   "error: statistics differ between 1 and %u host threads\n",
                   threads);
      status = 1;
    }
  }
  return status;
}

namespace {
constexpr const char *usage =
    "usage: trax-bench-timing [width height [config|- [host-threads "
    "[cornell|builder]]]]\n";

// A positive decimal argument, or an error naming it.
uint32_t positiveArgument(const char *text, const char *what) {
  char *end = nullptr;
  const unsigned long value = std::strtoul(text, &end, 10);
  if (end == text || *end != '\0' || value == 0 || value > 1u << 16)
    throw std::runtime_error(std::string(what) +
                             " must be a number from 1 to " + "65536, got '" +
                             text + "'");
  return static_cast<uint32_t>(value);
}

int run(int argc, char **argv) {
  const uint32_t width = argc > 1 ? positiveArgument(argv[1], "width") : 128;
  const uint32_t height = argc > 2 ? positiveArgument(argv[2], "height") : 128;
  timing::TimingConfig config;
  if (argc > 3 && std::string(argv[3]) != "-") {
    config = timing::loadTimingConfigFile(argv[3]);
  } else {
    config.icache = {4, 16, 2};
  }
  std::vector<unsigned> threadCounts{1, 2};
  if (argc > 4)
    threadCounts = {positiveArgument(argv[4], "host-threads")};
  const std::string only = argc > 5 ? argv[5] : "";
  if (!only.empty() && only != "cornell" && only != "builder")
    throw std::runtime_error("unknown workload '" + only + "'");
  int status = 0;
#ifdef TRAX_CORNELL_ELF
  if (only.empty() || only == "cornell")
    status |= runWorkload("samples/cornell (built by trax-cc) ray cast of the "
                          "Cornell box",
                          sim::loadProgramFile(TRAX_CORNELL_ELF), width, height,
                          config, threadCounts);
#else
  if (only == "cornell") {
    std::fprintf(stderr, "this build has no trax-cc: no samples/cornell\n");
    return 2;
  }
#endif
  if (only.empty() || only == "builder")
    status |= runWorkload(
        "builder-made ray cast (primary + shadow) of the Cornell box",
        timing::bench::rayCastProgram().program("raycast"), width, height,
        config, threadCounts);
  return status;
}
} // namespace

int main(int argc, char **argv) {
  if (argc > 1 &&
      (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::fputs(usage, stdout);
    return 0;
  }
  try {
    return run(argc, argv);
  } catch (const std::exception &error) {
    std::fprintf(stderr, "trax-bench-timing: %s\n%s", error.what(), usage);
    return 2;
  }
}
