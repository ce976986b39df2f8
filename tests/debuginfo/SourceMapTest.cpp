// SourceMap on a checked-in executable built by `trax-cc -g -O1 fault.cpp` (the ELF seed
// fuzz/corpus/elf/fault-debuginfo.elf; its source is quoted below), and on damaged copies.
//
//   1 #include <trax.hpp>
//   2 __attribute__((noinline)) int deref(int *p) { return *p; }
//   3 __attribute__((noinline)) void trax_main() {
//   4   int *bad = (int *)(long)(loadi(0, 0) * 4 + 0x40000);
//   5   printf("%d\n", deref(bad + 3));
//   6 }
#include "trax/debuginfo/SourceMap.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

using namespace trax::debuginfo;

namespace {

std::vector<uint8_t> readSeed() {
  std::ifstream in(TRAX_FUZZ_CORPUS "/elf/fault-debuginfo.elf", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(SourceMap, FunctionFileAndLineOfAnAddress) {
  SourceMap map = SourceMap::fromFile(TRAX_FUZZ_CORPUS "/elf/fault-debuginfo.elf");
  // deref is the first function in .text (0x1000); its load is on line 2.
  auto frames = map.frames(0x1000);
  ASSERT_EQ(frames.size(), 1u) << map.problem();
  EXPECT_EQ(map.problem(), "");
  EXPECT_EQ(frames[0].function, "deref");
  EXPECT_EQ(frames[0].file, "fault.cpp");
  EXPECT_EQ(frames[0].line, 2u);
  EXPECT_EQ(map.describe(0x1000).rfind("deref at fault.cpp:2", 0), 0u) << map.describe(0x1000);
}

TEST(SourceMap, InlinedFramesNameTheCaller) {
  SourceMap map = SourceMap::fromFile(TRAX_FUZZ_CORPUS "/elf/fault-debuginfo.elf");
  // Somewhere in trax_main the runtime's printf is inlined: its frames end in trax_main.
  bool sawInlined = false;
  for (uint32_t pc = 0x1000; pc < 0x1000 + 0x1cc; pc += 4) {
    auto frames = map.frames(pc);
    if (frames.size() > 1) {
      sawInlined = true;
      EXPECT_EQ(frames.back().function, "trax_main");
      EXPECT_EQ(frames.back().file, "fault.cpp");
      EXPECT_NE(map.describe(pc).find(", inlined into trax_main at fault.cpp:"),
                std::string::npos);
    }
  }
  EXPECT_TRUE(sawInlined);
}

TEST(SourceMap, AddressesOutsideTheLineTableHaveNoLocation) {
  SourceMap map = SourceMap::fromFile(TRAX_FUZZ_CORPUS "/elf/fault-debuginfo.elf");
  EXPECT_TRUE(map.frames(0x0).empty());
  EXPECT_TRUE(map.frames(0x80000000u).empty());
  EXPECT_EQ(map.describe(0x80000000u), "");
}

TEST(SourceMap, NotAnElfFileIsAnEmptyMapWithAReason) {
  const uint8_t junk[] = {'n', 'o', 't', ' ', 'e', 'l', 'f'};
  SourceMap map = SourceMap::fromImage(junk, "junk.bin");
  EXPECT_TRUE(map.frames(0x1000).empty());
  EXPECT_EQ(map.problem().rfind("junk.bin: ", 0), 0u) << map.problem();
}

TEST(SourceMap, MissingFileIsAnEmptyMapWithAReason) {
  SourceMap map = SourceMap::fromFile("/nonexistent/program.elf");
  EXPECT_EQ(map.describeIsolated({0x1000}), std::vector<std::string>{""});
  EXPECT_NE(map.problem().find("cannot open"), std::string::npos);
}

TEST(SourceMap, ProgramWithoutDebugInformationSaysSo) {
  SourceMap map = SourceMap::fromFile(TRAX_FUZZ_CORPUS "/elf/mandelbrot-demo.elf");
  EXPECT_EQ(map.describe(0x1000), "");
  EXPECT_NE(map.problem().find("trax-cc -g"), std::string::npos) << map.problem();
}

TEST(SourceMap, IsolatedLookupsMatchInProcessOnes) {
  SourceMap map = SourceMap::fromFile(TRAX_FUZZ_CORPUS "/elf/fault-debuginfo.elf");
  std::vector<uint32_t> pcs{0x1000, 0x1010, 0x1040, 0x90000000u};
  std::vector<std::string> isolated = map.describeIsolated(pcs);
  ASSERT_EQ(isolated.size(), pcs.size());
  for (size_t k = 0; k < pcs.size(); ++k)
    EXPECT_EQ(isolated[k], map.describe(pcs[k])) << k;
  EXPECT_EQ(map.problem(), "");
}

// Found by flipping each byte of the debug sections in turn: this damaged .debug_line header
// makes LLVM 19's reader dereference a wild pointer (SEGV). The isolated lookup survives it
// and says why there is no location.
TEST(SourceMap, DebugInformationThatCrashesLlvmIsReportedAsDamaged) {
  SourceMap map = SourceMap::fromFile(TRAX_FUZZ_REGRESSIONS
                                      "/elf/damaged-debug-line-crashes-llvm19.elf");
  std::vector<uint32_t> pcs;
  for (uint32_t pc = 0x1000; pc < 0x1040; pc += 4)
    pcs.push_back(pc);
  std::vector<std::string> texts = map.describeIsolated(pcs);
  EXPECT_EQ(texts.size(), pcs.size());
  EXPECT_NE(map.problem().find("the debug information is damaged"), std::string::npos)
      << map.problem();
}

// Every seventh byte of the debug sections flipped in turn: isolated lookups never crash the
// caller, whatever LLVM's reader does with the damage.
TEST(SourceMap, DamagedDebugSectionsDoNotCrashTheCaller) {
  std::vector<uint8_t> elf = readSeed();
  ASSERT_GT(elf.size(), 0xf59u);
  for (size_t at = 0x250; at < 0xf59; at += 7 * 8) { // .debug_loclists .. .debug_line_str
    std::vector<uint8_t> copy = elf;
    copy[at] ^= 0xff;
    SourceMap map = SourceMap::fromImage(copy, "damaged.elf");
    EXPECT_EQ(map.describeIsolated({0x1000, 0x1020}).size(), 2u);
  }
}

} // namespace
