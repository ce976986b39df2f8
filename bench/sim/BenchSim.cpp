// Speed of the functional simulator on ALU/FP-heavy code (mandelbrot, built
// with the program builder) with 1 and 2 host threads, and the ratio to a
// native build of the same computation. Run: ninja bench-sim (or
// build/bin/trax-bench-sim [width height iterations]).
#include "trax/sim/DemoPrograms.h"
#include "trax/sim/Machine.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <thread>

using namespace trax;
using namespace trax::sim;

int main(int argc, char **argv) {
  uint32_t width = argc > 1 ? std::atoi(argv[1]) : 256;
  uint32_t height = argc > 2 ? std::atoi(argv[2]) : 256;
  uint32_t iterations = argc > 3 ? std::atoi(argv[3]) : 512;
  const int repetitions = 3;
  Program program = mandelbrotProgram(iterations).program("mandelbrot");
  ChipConfig chip; // 32 x 32 threads, as a TRaX chip

  double nativeBest = 1e30;
  NativeMandelbrot native;
  for (int r = 0; r < repetitions; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    native = mandelbrotNative(width, height, iterations, chip.tms * chip.tps);
    nativeBest = std::min(nativeBest, std::chrono::duration<double>(
                                          std::chrono::steady_clock::now() - t0)
                                          .count());
  }
  std::printf("mandelbrot %ux%u, %u iterations, %u threads (%u TMs x %u TPs)\n",
              width, height, iterations, chip.tms * chip.tps, chip.tms,
              chip.tps);
  std::printf("native (same binary32 operations, 1 core): %.4f s\n",
              nativeBest);
  std::printf("%-13s %14s %10s %12s %18s %16s %14s\n", "host threads",
              "instructions", "seconds", "M instr/s", "M instr/s/thread",
              "M instr/CPU-s", "x native time");
  unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  int status = 0;
  for (unsigned threads : {1u, 2u}) {
    if (threads > cores && threads > 1)
      std::printf("(only %u host cores)\n", cores);
    chip.hostThreads = threads;
    double best = 1e30, bestCpu = 1e30;
    uint64_t instructions = 0;
    for (int r = 0; r < repetitions; ++r) {
      MemoryImage image;
      addFrameBuffer(image, width, height, chip.tms);
      finishImage(image, chip.globalWords);
      Machine machine(program, chip, image);
      std::clock_t cpu0 = std::clock();
      RunResult result = machine.run([](std::string_view) {});
      // CPU time of the whole process: shows the cost per instruction even on a
      // busy host.
      bestCpu = std::min(bestCpu, double(std::clock() - cpu0) / CLOCKS_PER_SEC);
      if (result.fault) {
        std::fprintf(stderr, "%s\n", result.fault->message.c_str());
        return 1;
      }
      best = std::min(best, result.stats.hostSeconds);
      instructions = result.stats.instructions;
      // The simulated image must be the native one, bit for bit.
      uint32_t fb = image.slot(TRAX_START_FB);
      for (size_t k = 0; k < native.rgb.size(); k += 97)
        if (machine.readGlobal(fb + static_cast<uint32_t>(k)) !=
            std::bit_cast<uint32_t>(native.rgb[k]))
          status = 1;
    }
    double rate = instructions / best / 1e6;
    std::printf("%-13u %14llu %10.4f %12.1f %18.1f %16.1f %14.1f\n", threads,
                static_cast<unsigned long long>(instructions), best, rate,
                rate / threads, instructions / bestCpu / 1e6,
                best / nativeBest);
  }
  if (status)
    std::fprintf(stderr,
                 "error: the simulated image differs from the native one\n");
  return status;
}
