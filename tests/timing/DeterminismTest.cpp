// Results of the cycle-level model do not depend on the number of host threads:
// cycles, every statistic, the image and the program's output are identical for
// 1, 2 and 3 host threads.
#include "TimingTestUtil.h"

#include "trax/sim/DemoPrograms.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace trax::timing {
namespace {

nlohmann::json withoutHost(nlohmann::json j) {
  j.erase("host");
  return j;
}

TEST(TimingDeterminism, MandelbrotIdenticalForAnyHostThreadCount) {
  sim::ProgramBuilder p = sim::mandelbrotProgram(32);
  const uint32_t w = 24, h = 16;
  TimingConfig c = test::config("ICACHE 2 4 2");
  std::optional<nlohmann::json> first;
  std::vector<uint32_t> firstImage;
  for (unsigned hostThreads : {1u, 2u, 3u}) {
    auto r = test::run(p, test::chip(4, 8, hostThreads), c, w, h);
    ASSERT_FALSE(r.result.fault) << r.result.fault->message;
    EXPECT_GT(r.stats().total.l1.accesses + r.stats().total.l1.stores, 0u);
    test::expectCyclesAccountedFor(r.stats());
    nlohmann::json j = withoutHost(timingStatsJson(r.stats(), c));
    std::vector<uint32_t> image;
    for (uint32_t k = 0; k < w * h * 3; ++k)
      image.push_back(r.machine->readGlobal(r.frameBuffer + k));
    if (!first) {
      first = j;
      firstImage = image;
      continue;
    }
    EXPECT_EQ(j, *first) << "host threads " << hostThreads;
    EXPECT_EQ(image, firstImage);
  }
}

TEST(TimingDeterminism, ProgramOutputIdenticalForAnyHostThreadCount) {
  // Every thread prints its id three times, an frcp (16 cycles) apart, and
  // threads of different TMs interleave: the printed text, in its order, is
  // the same for 1, 2 and 3 host threads.
  using isa::Op;
  using namespace sim::reg;
  sim::ProgramBuilder p;
  p.r(Op::THREADID, t(0), zero);
  p.i(Op::ADDI, t(1), zero, 3);
  auto loop = p.newLabel();
  p.bind(loop);
  p.r(Op::PRINTI, zero, t(0));
  p.r(Op::FRCP, t(2), t(2));
  p.r(Op::FADD, t(3), t(2), t(2)); // waits for the frcp
  p.i(Op::ADDI, t(1), t(1), -1);
  p.branch(Op::BNE, t(1), zero, loop);
  p.halt();
  std::optional<std::string> first;
  for (unsigned hostThreads : {1u, 2u, 3u}) {
    auto r = test::run(p, test::chip(4, 4, hostThreads));
    ASSERT_FALSE(r.result.fault) << r.result.fault->message;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 4 * 4 * 3);
    if (!first)
      first = r.output;
    else
      EXPECT_EQ(r.output, *first) << "host threads " << hostThreads;
  }
}

TEST(TimingDeterminism, FunctionalResultsMatchTheFunctionalSimulator) {
  // The timing model runs the same step() semantics: same image, same
  // instruction mix.
  sim::ProgramBuilder p = sim::mandelbrotProgram(16);
  const uint32_t w = 8, h = 8;
  sim::ChipConfig c = test::chip(2, 4, 1);
  auto timed = test::run(p, c, test::config(), w, h);
  ASSERT_FALSE(timed.result.fault);
  sim::Program program = p.program("test.elf");
  MemoryImage image;
  sim::addFrameBuffer(image, w, h, c.tms);
  sim::finishImage(image, c.globalWords);
  sim::Machine functional(program, c, image);
  sim::RunResult f = functional.run([](std::string_view) {});
  ASSERT_FALSE(f.fault);
  EXPECT_EQ(timed.stats().total.issued, f.stats.instructions);
  const uint32_t fb = image.slot(TRAX_START_FB);
  for (uint32_t k = 0; k < w * h * 3; ++k)
    ASSERT_EQ(timed.machine->readGlobal(fb + k), functional.readGlobal(fb + k))
        << k;
}

} // namespace
} // namespace trax::timing
