// The same program and options give bit-identical memory, output and counts for
// any number of host threads and any quantum (for race-free programs).
#include "TestUtil.h"

#include "trax/sim/DemoPrograms.h"

#include <bit>
#include <gtest/gtest.h>

namespace trax::sim {
namespace {

using isa::Op;
using namespace reg;

struct Outcome {
  std::vector<uint32_t> fb;
  std::string output;
  RunStats stats;
};

Outcome runMandelbrot(unsigned hostThreads, uint64_t quantum) {
  ProgramBuilder p = mandelbrotProgram(64);
  ChipConfig chip = test::smallChip(4, 8);
  chip.hostThreads = hostThreads;
  chip.quantum = quantum;
  auto r = test::runProgram(p, chip, 48, 32);
  EXPECT_FALSE(r.result.fault);
  Outcome o;
  uint32_t fb = r.machine->readGlobal(TRAX_START_FB);
  for (uint32_t k = 0; k < 48 * 32 * 3; ++k)
    o.fb.push_back(r.machine->readGlobal(fb + k));
  o.output = r.output;
  o.stats = r.result.stats;
  return o;
}

TEST(Determinism, MandelbrotIdenticalForAnyHostThreadCountAndQuantum) {
  Outcome ref = runMandelbrot(1, 1 << 20);
  for (auto [threads, quantum] :
       {std::pair{2u, uint64_t(1) << 20}, std::pair{3u, uint64_t(97)},
        std::pair{8u, uint64_t(5000)}}) {
    Outcome o = runMandelbrot(threads, quantum);
    EXPECT_EQ(o.fb, ref.fb);
    EXPECT_EQ(o.stats.instructions, ref.stats.instructions);
    EXPECT_EQ(o.stats.byOp, ref.stats.byOp);
  }
}

TEST(Determinism, MatchesTheNativeComputation) {
  Outcome sim = runMandelbrot(2, 1 << 20);
  NativeMandelbrot native = mandelbrotNative(48, 32, 64, 32);
  ASSERT_EQ(sim.fb.size(), native.rgb.size());
  for (size_t k = 0; k < sim.fb.size(); ++k)
    ASSERT_EQ(sim.fb[k], std::bit_cast<uint32_t>(native.rgb[k])) << k;
  EXPECT_EQ(sim.stats.instructions, native.simulatedInstructions);
}

TEST(Determinism, PrintedOutputIdenticalAcrossHostThreads) {
  ProgramBuilder p;
  p.r(Op::THREADID, a0, 0);
  p.r(Op::RAND, a1, 0);
  auto loop = p.newLabel();
  p.li(t(0), 3);
  p.bind(loop);
  p.r(Op::PRINTI, 0, a0);
  p.r(Op::PRINTF, 0, a1);
  p.r(Op::GINC, a2, zero);
  p.r(Op::PRINTI, 0, a2);
  p.i(Op::ADDI, t(0), t(0), -1);
  p.branch(Op::BNE, t(0), zero, loop);
  p.halt();
  std::string ref;
  for (unsigned h : {1u, 2u, 4u}) {
    ChipConfig chip = test::smallChip(3, 5);
    chip.hostThreads = h;
    auto r = test::runProgram(p, chip);
    ASSERT_FALSE(r.result.fault);
    if (ref.empty())
      ref = r.output;
    EXPECT_EQ(r.output, ref);
  }
  EXPECT_EQ(ref.substr(0, 2), "0\n");
}

} // namespace
} // namespace trax::sim
