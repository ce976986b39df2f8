// trax-sim: the functional simulator. Exit status: 0 success, 1 the simulated
// program faulted, 2 usage or input error (bad flag, missing/malformed file,
// impossible chip).
#include "ImageOutput.h"
#include "Options.h"
#include "Report.h"

#include "trax/isa/Disassembler.h"
#include "trax/profile/Session.h"
#include "trax/profile/TimingStalls.h"
#include "trax/scene/SceneMemory.h"
#include "trax/debuginfo/FaultLocation.h"
#include "trax/debugger/Run.h"
#include "trax/sim/Machine.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

using namespace trax;

namespace {

int disassemble(const sim::Program &p) {
  for (size_t k = 0; k < p.text.size(); ++k)
    std::printf("%08x: %08x  %s\n", static_cast<unsigned>(p.textBase + 4 * k),
                p.text[k], isa::disassemble(p.text[k]).c_str());
  return 0;
}

int run(const simtool::Options &o) {
  sim::Program program = sim::loadProgramFile(o.program);
  if (o.disassemble)
    return disassemble(program);
  if (!o.profileFile.empty() && (o.debug || !o.debugScript.empty()))
    throw std::runtime_error("--profile and --debug cannot be combined (profile the "
                             "program in a run of its own)");
  std::optional<profile::Session> profiler; // before the run: FILE must be writable
  if (!o.profileFile.empty())
    profiler.emplace(o.profileFile, o.program, program, o.chip.fma, o.timing.active());
  // Before the memory image is built: it is as large as the scene and frame buffer.
  sim::checkHostMemory(o.chip, sim::chipMemoryParts(o.chip));
  MemoryImage image;
  sim::addFrameBuffer(image, o.width, o.height, o.chip.tms, o.chip.globalWords);
  for (const auto &part : o.imageParts)
    part(image, program);
  sim::finishImage(image, o.chip.globalWords);
  if (o.explainLayout) {
    scene::explainLayout(image, std::cout);
    return 0;
  }
  if (o.timing.active() && (o.debug || !o.debugScript.empty()))
    throw std::runtime_error("--debug runs the functional model; drop --timing (the "
                             "cycle-level model has no debugger, docs/debugger.md)");
  if (o.timing.active()) {
    timing::TimingRunFiles files{o.program, o.statsFile, o.quiet, nullptr,
                                 o.width * o.height * 3};
    if (!o.output.empty())
      files.writeImage = [&](const std::vector<uint32_t> &words) {
        std::vector<float> rgb(words.size());
        for (size_t k = 0; k < words.size(); ++k)
          rgb[k] = std::bit_cast<float>(words[k]);
        simtool::writeImage(o.output, o.width, o.height, rgb);
      };
    timing::PcProfile pcProfile;
    if (profiler) {
      files.profile = &pcProfile;
      files.observer = &profiler->observer();
    }
    const int status = timing::runTimingMode(program, o.chip, image, o.timing, files);
    if (profiler)
      profiler->finish(profile::stallTable(pcProfile), pcProfile.cycles, o.quiet);
    return status;
  }
  sim::Machine machine(program, o.chip, image);
  if (profiler)
    machine.setObserver(&profiler->observer());
  if (o.debug || !o.debugScript.empty())
    return debugger::runDebugSession(machine, program, o.program, o.debugScript, o.debugThread);
  sim::RunResult result = machine.run([](std::string_view bytes) {
    std::fwrite(bytes.data(), 1, bytes.size(), stdout);
  });
  std::fflush(stdout);
  if (!o.quiet)
    std::fputs(simtool::summaryText(result, o.chip).c_str(), stderr);
  if (!o.statsFile.empty()) {
    std::ofstream js(o.statsFile);
    js << simtool::statsJson(result, o.chip, o.program).dump(2) << "\n";
    if (!js)
      throw std::runtime_error(o.statsFile + ": cannot write statistics");
  }
  if (profiler)
    profiler->finish({}, 0, o.quiet);
  if (result.fault) {
    std::fprintf(stderr, "trax-sim: %s\n", result.fault->message.c_str());
    std::fputs(debuginfo::faultLocationText(*result.fault,
                                             debuginfo::SourceMap::fromFile(o.program))
                   .c_str(),
               stderr);
    return 1;
  }
  if (!o.output.empty()) {
    uint32_t fb = image.slot(TRAX_START_FB);
    std::vector<float> rgb(size_t(o.width) * o.height * 3);
    for (size_t k = 0; k < rgb.size(); ++k)
      rgb[k] = std::bit_cast<float>(
          machine.readGlobal(fb + static_cast<uint32_t>(k)));
    simtool::writeImage(o.output, o.width, o.height, rgb);
  }
  return 0;
}

} // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "trax-sim: runs a TRaX executable on a functional model of the chip"};
  simtool::Options options;
  simtool::addOptions(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    if (e.get_exit_code() == 0) // --help
      return app.exit(e);
    std::fprintf(stderr, "trax-sim: error: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    return run(options);
  } catch (const sim::LoadError &e) {
    std::fprintf(stderr, "trax-sim: error: %s\n", e.what());
  } catch (const sim::ConfigError &e) {
    std::fprintf(stderr, "trax-sim: error: %s\n", e.what());
  } catch (const std::exception &e) {
    std::fprintf(stderr, "trax-sim: error: %s\n", e.what());
  }
  return 2;
}
