// Small TRaX programs built with ProgramBuilder: the demo (trax-mkdemo), the
// speed benchmark (bench/sim) and the simulator tests share them.
#pragma once

#include "trax/sim/ProgramBuilder.h"

#include <cstdint>

namespace trax::sim {

// Mandelbrot set over [-2, 1] x [-1.2, 1.2]: threads take pixels with atomicinc
// (global register 0) until all XRES x YRES are done and store (v, v^2, sqrt v)
// with v = n / maxIter, n the escape iteration count. The inner loop is 12
// ALU/FP/branch instructions.
ProgramBuilder mandelbrotProgram(uint32_t maxIterations);

// The same computation on the host, in the same binary32 operations in the same
// order: returns the frame buffer (row 0 at the bottom) and the instruction
// count the simulated program executes for it.
struct NativeMandelbrot {
  std::vector<float> rgb;
  uint64_t simulatedInstructions = 0;
};
NativeMandelbrot mandelbrotNative(uint32_t width, uint32_t height,
                                  uint32_t maxIterations, uint32_t threads);

} // namespace trax::sim
