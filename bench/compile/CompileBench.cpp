// Compile time of trax-cc (a subprocess, as a user runs it) on the spheres
// sample:
//   full      -O2 to a TRaX executable (front end, whole-program optimisation,
//   codegen, trax-ld) ir-only   -O2 -emit-llvm (front end and optimisation, no
//   backend) host      --host -O2 (the rules, then clang++ and the host link)
// Goal: the full -O2 compile well under a second.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

// CPU seconds used by finished child processes so far (independent of other
// load).
double childCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void compile(benchmark::State &state, const std::string &options,
             const char *output) {
  std::string out = (std::filesystem::temp_directory_path() / output).string();
  std::string command =
      std::string(TRAX_CC) + " " + options + " " + TRAX_SPHERES + " -o " + out;
  double cpuBefore = childCpuSeconds();
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError(("failed: " + command).c_str());
      break;
    }
  }
  // The compiler's own CPU time per compile: the figure to compare under a
  // loaded machine.
  state.counters["cpu_s_per_compile"] =
      (childCpuSeconds() - cpuBefore) / static_cast<double>(state.iterations());
  std::filesystem::remove(out);
}

void BM_SpheresFull(benchmark::State &state) {
  compile(state, "-O2", "bench-spheres.trax");
}
void BM_SpheresIrOnly(benchmark::State &state) {
  compile(state, "-O2 -emit-llvm", "bench-spheres.bc");
}
void BM_SpheresHost(benchmark::State &state) {
  compile(state, "--host -O2", "bench-spheres-host");
}

BENCHMARK(BM_SpheresFull)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_SpheresIrOnly)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_SpheresHost)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

} // namespace

BENCHMARK_MAIN();
