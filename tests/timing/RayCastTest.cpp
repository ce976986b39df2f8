// The benchmark's ray caster on the Cornell box at a small size: the
// cycle-level model renders the functional simulator's image, identically for 1
// and 2 host threads, and its memory system sees the traffic a ray caster
// makes.
#include "RayCastProgram.h"
#include "TimingTestUtil.h"

#include "trax/scene/SceneMemory.h"

#include <gtest/gtest.h>

namespace trax::timing {
namespace {

MemoryImage cornell(uint32_t width, uint32_t height,
                    const sim::ChipConfig &chip) {
  MemoryImage image;
  sim::addFrameBuffer(image, width, height, chip.tms);
  scene::SceneOptions o;
  const std::string dir = std::string(TRAX_SOURCE_DIR) + "/samples/cornell/";
  o.model = dir + "cornell.obj";
  o.viewFile = dir + "cornell.view";
  o.lightFile = dir + "cornell.light";
  o.width = static_cast<int>(width);
  o.height = static_cast<int>(height);
  o.numTMs = static_cast<int>(chip.tms);
  o.numThreads = static_cast<int>(chip.tms * chip.tps);
  o.memoryWords = chip.globalWords;
  scene::addSceneParts(o, image);
  return image;
}

TEST(TimingRayCast, CornellMatchesFunctionalAndHostThreadCount) {
  const uint32_t w = 16, h = 16;
  sim::ChipConfig chip = test::chip(4, 8, 1);
  const sim::Program program = bench::rayCastProgram().program("raycast");
  const MemoryImage image = cornell(w, h, chip);
  const uint32_t fb = image.slot(TRAX_START_FB);
  sim::Machine functional(program, chip, image);
  ASSERT_FALSE(functional.run([](std::string_view) {}).fault);
  unsigned lit = 0;
  for (uint32_t k = 0; k < w * h * 3; ++k)
    lit += functional.readGlobal(fb + k) != 0;
  EXPECT_GT(lit, w * h); // most pixels hit a wall

  TimingConfig config = test::config("ICACHE 2 8 2");
  std::optional<nlohmann::json> first;
  for (unsigned threads : {1u, 2u}) {
    chip.hostThreads = threads;
    TimingMachine machine(program, chip, config, image);
    TimingResult r = machine.run([](std::string_view) {});
    ASSERT_FALSE(r.fault) << r.fault->message;
    for (uint32_t k = 0; k < w * h * 3; ++k)
      ASSERT_EQ(machine.readGlobal(fb + k), functional.readGlobal(fb + k)) << k;
    const TimingStats &s = r.stats;
    test::expectCyclesAccountedFor(s);
    EXPECT_GT(s.total.l1.hits,
              s.total.l1.misses); // BVH nodes and triangles are reused
    EXPECT_GT(s.l2[0].accesses, 0u);
    EXPECT_GT(s.dram[0].reads + s.dram[1].reads + s.dram[2].reads +
                  s.dram[3].reads,
              0u);
    EXPECT_EQ(s.total.l1.stores, uint64_t(w) * h * 3);
    EXPECT_EQ(s.atomics, uint64_t(w) * h + chip.tms * chip.tps);
    nlohmann::json j = timingStatsJson(s, config);
    j.erase("host");
    if (!first)
      first = j;
    else
      EXPECT_EQ(j, *first);
  }
}

} // namespace
} // namespace trax::timing
