#include "Options.h"
#include "SceneCli.h"

namespace trax::simtool {

void addOptions(CLI::App &app, Options &o) {
  app.add_option("program", o.program, "TRaX executable (ELF)")->required();
  app.add_option(
      "-o,--output", o.output,
      "write the frame buffer to this image (PNG, PPM, EXR, ... by extension)");
  app.add_option("--profile", o.profileFile,
                 "write a source-level profile: FILE (JSON), FILE.folded (flame-graph "
                 "stacks), FILE.annotated.txt (docs/profiler.md)")
      ->check(CLI::Validator(
          [](std::string &file) {
            return file.empty() ? std::string("--profile needs a file name") : std::string();
          },
          "FILE"));
  app.add_option("--width", o.width, "image width in pixels")
      ->check(CLI::Range(1u, 16384u));
  app.add_option("--height", o.height, "image height in pixels")
      ->check(CLI::Range(1u, 16384u));
  app.add_option("--tms,--num-TMs,--num-cores", o.chip.tms,
                 "thread multiprocessors (TMs)")
      ->check(CLI::Range(1u, 4096u));
  app.add_option("--tps,--num-thread-procs", o.chip.tps,
                 "thread processors per TM")
      ->check(CLI::Range(1u, 4096u));
  app.add_option("--num-l2s", o.chip.numL2s,
                 "L2 caches (for l2id: TMs are split evenly)")
      ->check(CLI::Range(1u, 4096u));
  app.add_option("--num-globals", o.chip.numGlobals,
                 "global registers (and semaphores)")
      ->check(CLI::Range(1u, 65536u));
  app.add_option("--local-store-size", o.chip.localStoreSize,
                 "bytes of local store per thread (multiple of 16)");
  app.add_option("--mem-size", o.chip.globalWords,
                 "global memory capacity in words")
      ->check(CLI::Range(uint64_t(1), uint64_t(1) << 32));
  app.add_option("--host-memory", o.chip.hostMemory,
                 "host memory the simulated memories may take, e.g. 8GiB (default: the "
                 "host's physical memory or cgroup limit)")
      ->transform(CLI::AsSizeValue(false));
  app.add_option("--seed", o.chip.seed,
                 "seed of every thread's rand generator");
  app.add_flag("--fma", o.chip.fma,
               "the chip has the fused multiply-add feature");
  app.add_option(
      "--max-instructions", o.chip.maxInstructions,
      "fault when a thread would execute more than this many instructions");
  app.add_option("--quantum", o.chip.quantum,
                 "instructions a thread runs per round at most (results do not "
                 "depend on it "
                 "unless the program races)")
      ->check(CLI::Range(uint64_t(1), uint64_t(1) << 40));
  app.add_option(
         "--host-threads,--simulation-threads", o.chip.hostThreads,
         "host threads (default: all cores); results do not depend on it")
      ->check(CLI::Range(0u, 1024u));
  app.add_option("--stats", o.statsFile,
                 "write the run statistics as JSON to this file");
  app.add_flag("--disassemble", o.disassemble,
               "print the decoded program and exit");
  app.add_flag("-q,--quiet", o.quiet, "no summary on stderr");
  app.add_flag("--debug", o.debug,
               "debug one thread at a gdb-like prompt (commands from stdin; docs/debugger.md)");
  app.add_option("--debug-script", o.debugScript,
                 "debugger commands from this file instead of stdin (implies --debug)");
  app.add_option("--debug-thread", o.debugThread, "the thread debugged first (default 0)");
  addSceneOptions(app, o);
  timing::addTimingOptions(app, o.timing);
}

} // namespace trax::simtool
