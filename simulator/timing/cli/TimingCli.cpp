#include "trax/timing/TimingCli.h"

#include "trax/debuginfo/FaultLocation.h"
#include "trax/timing/Progress.h"
#include "trax/timing/TimingMachine.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace trax::timing {

void addTimingOptions(CLI::App &app, TimingCliOptions &o) {
  app.add_flag(
      "--timing", o.enabled,
      "cycle-level simulation (docs/timing.md): cycles, stalls, caches, DRAM");
  app.add_option("--config-file", o.configFile,
                 "timing configuration (simtrax's format and TRaX's keywords; "
                 "implies --timing)")
      ->check(CLI::ExistingFile);
  app.add_flag("--l1-off", o.l1Off, "timing: no L1 data caches");
  app.add_flag("--l2-off", o.l2Off, "timing: no L2 caches");
  app.add_flag("--disable-usimm,--flat-dram", o.flatDram,
               "timing: every DRAM access takes the MEMORY latency (no "
               "channels, banks, rows)");
  app.add_option("--num-icaches", o.numIcaches,
                 "timing: instruction caches per TM")
      ->check(CLI::Range(1u, 1024u));
  app.add_option("--num-icache-banks", o.icacheBanks,
                 "timing: banks per instruction cache")
      ->check(CLI::Range(1u, 1024u));
  app.add_option("--clock-ghz", o.clockGHz,
                 "timing: clock frequency for times and bandwidths")
      ->check(CLI::Range(0.001, 1000.0));
  app.add_option("--stop-cycle", o.stopCycle,
                 "timing: stop after this many cycles");
  app.add_option("--max-cycles", o.maxCycles,
                 "timing: a run not finished after this many cycles is an "
                 "error that says where every thread is (exit status 1; "
                 "implies --timing)");
  app.add_option("--progress", o.progress,
                 "timing: progress bar on stderr: auto (when it is a "
                 "terminal), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}));
}

TimingConfig timingConfigFrom(const TimingCliOptions &o) {
  TimingConfig c = o.configFile.empty() ? TimingConfig{}
                                        : loadTimingConfigFile(o.configFile);
  if (o.l1Off)
    c.l1.enabled = false;
  if (o.l2Off)
    c.l2.enabled = false;
  if (o.flatDram)
    c.dram.flat = true;
  if (o.numIcaches)
    c.icache.count = *o.numIcaches;
  if (o.icacheBanks)
    c.icache.banks = *o.icacheBanks;
  if (o.clockGHz)
    c.clockGHz = *o.clockGHz;
  c.validate();
  return c;
}

int runTimingMode(const sim::Program &program, const sim::ChipConfig &chip,
                  const MemoryImage &image, const TimingCliOptions &o,
                  const TimingRunFiles &files) {
  const TimingConfig config = timingConfigFrom(o);
  TimingMachine machine(program, chip, config, image);
  TimingOptions run;
  run.stopCycle = o.stopCycle;
  run.maxCycles = o.maxCycles;
  run.profile = files.profile;
  run.observer = files.observer;
  const bool showProgress =
      o.progress == "on" ||
      (o.progress == "auto" && !files.quiet && isatty(STDERR_FILENO));
  std::optional<ProgressBar> bar;
  if (showProgress) {
    bar.emplace(stderr);
    // TRaX programs hand out pixels with atomicinc on global register 0: its
    // value over the pixel count is how far the frame is (or the cycle over
    // --stop-cycle, if that is nearer).
    const uint64_t pixels =
        uint64_t(image.slot(TRAX_XRES)) * image.slot(TRAX_YRES);
    run.progress = [&, pixels](uint64_t cycle, uint64_t instructions) {
      double done = pixels ? std::min(1.0, double(machine.globalRegister(0)) /
                                               double(pixels))
                           : 0;
      if (o.stopCycle)
        done =
            std::max(done, std::min(1.0, double(cycle) / double(o.stopCycle)));
      bar->update(cycle, instructions, done);
    };
  }
  TimingResult result = machine.run(
      [](std::string_view bytes) {
        std::fwrite(bytes.data(), 1, bytes.size(), stdout);
      },
      run);
  if (bar)
    bar->finish();
  std::fflush(stdout);
  if (!files.quiet)
    std::fputs(timingSummary(result.stats, config).c_str(), stderr);
  if (!files.statsFile.empty()) {
    nlohmann::json j = timingStatsJson(result.stats, config);
    j["program"] = files.programName;
    j["fault"] = result.fault ? nlohmann::json(result.fault->message)
                              : nlohmann::json(nullptr);
    std::ofstream js(files.statsFile);
    js << j.dump(2) << "\n";
    if (!js)
      throw std::runtime_error(files.statsFile + ": cannot write statistics");
  }
  if (result.fault) {
    std::fprintf(stderr, "trax-sim: %s\n", result.fault->message.c_str());
    std::fputs(
        debuginfo::faultLocationText(
            *result.fault, debuginfo::SourceMap::fromFile(files.programName))
            .c_str(),
        stderr);
    return 1;
  }
  if (files.writeImage) {
    const uint32_t fb = image.slot(TRAX_START_FB);
    std::vector<uint32_t> words(files.frameBufferWords);
    for (uint32_t k = 0; k < files.frameBufferWords; ++k)
      words[k] = machine.readGlobal(fb + k);
    files.writeImage(words);
  }
  return 0;
}

} // namespace trax::timing
