// The text trax-sim prints under a fault: the source line, and a deadlock's thread groups.
#include "trax/debuginfo/FaultLocation.h"

#include <gtest/gtest.h>

using namespace trax;
using namespace trax::debuginfo;

namespace {

SourceMap seedMap() { return SourceMap::fromFile(TRAX_FUZZ_CORPUS "/elf/fault-debuginfo.elf"); }

TEST(FaultLocation, ThreadRanges) {
  EXPECT_EQ(threadRanges({}), "");
  EXPECT_EQ(threadRanges({5}), "5");
  EXPECT_EQ(threadRanges({0, 1, 2, 3, 7, 9, 10}), "0-3, 7, 9-10");
  EXPECT_EQ(threadRanges({0, 2, 4, 6}, 2), "0, 2, ...");
}

TEST(FaultLocation, MemoryFaultGetsItsSourceLine) {
  sim::FaultReport f;
  f.kind = sim::FaultKind::LocalOutOfRange;
  f.pc = 0x1000;
  EXPECT_EQ(faultLocationText(f, seedMap()).rfind("  at deref at fault.cpp:2", 0), 0u);
}

TEST(FaultLocation, NoDebugInformationGivesAHint) {
  sim::FaultReport f;
  f.pc = 0x1000;
  SourceMap none = SourceMap::fromFile(TRAX_FUZZ_CORPUS "/elf/mandelbrot-demo.elf");
  std::string text = faultLocationText(f, none);
  EXPECT_NE(text.find("(no source location: "), std::string::npos) << text;
  EXPECT_NE(text.find("trax-cc -g"), std::string::npos) << text;
}

TEST(FaultLocation, DeadlockGroupsThreadsByStateAndPlace) {
  sim::FaultReport f;
  f.kind = sim::FaultKind::Deadlock;
  f.pc = 0x1000;
  using S = sim::ThreadStatus;
  f.threadPlaces = {{0, 0x1010, S::Halted},      {1, 0x1000, S::BarrierWait},
                    {2, 0x1000, S::BarrierWait}, {3, 0x1000, S::BarrierWait},
                    {4, 0x1008, S::SemaphoreWait}, {5, 0x1000, S::BarrierWait}};
  std::string text = faultLocationText(f, seedMap());
  EXPECT_NE(text.find("  4 threads wait at a barrier at pc 0x00001000 in deref at fault.cpp:2"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(": threads 1-3, 5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  1 thread waits for a semaphore at pc 0x00001008"), std::string::npos);
  EXPECT_NE(text.find("  1 thread has halted at pc 0x00001010"), std::string::npos);
  EXPECT_NE(text.find(": thread 0\n"), std::string::npos);
}

TEST(FaultLocation, DeadlockWithoutDebugInformationStillListsThreads) {
  sim::FaultReport f;
  f.kind = sim::FaultKind::Deadlock;
  f.threadPlaces = {{0, 0x1010, sim::ThreadStatus::Halted},
                    {1, 0x1000, sim::ThreadStatus::BarrierWait}};
  std::string text = faultLocationText(f, SourceMap::fromFile("/nonexistent.elf"));
  EXPECT_NE(text.find("  1 thread waits at a barrier at pc 0x00001000: thread 1\n"),
            std::string::npos)
      << text;
}

} // namespace
