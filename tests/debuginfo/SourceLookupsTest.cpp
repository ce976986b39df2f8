// The lookups the profiler and the debugger share (SourceMap::symbolAt, addresses, the
// absolute path of a frame), on the checked-in `trax-cc -g -O1 fault.cpp` executable whose
// source SourceMapTest.cpp quotes: deref at 0x1000 (line 2), trax_main after it (lines 4-5).
#include "trax/debuginfo/SourceMap.h"

#include <gtest/gtest.h>

using namespace trax::debuginfo;

namespace {

const char *const Seed = TRAX_FUZZ_CORPUS "/elf/fault-debuginfo.elf";

TEST(SourceLookups, FunctionSymbolsAreDemangledAndBounded) {
  SourceMap map = SourceMap::fromFile(Seed);
  const FunctionSymbol *deref = map.symbolAt(0x1000);
  ASSERT_NE(deref, nullptr);
  EXPECT_EQ(deref->name, "deref(int*)");
  const FunctionSymbol *main = map.symbolAt(0x1008);
  ASSERT_NE(main, nullptr);
  EXPECT_EQ(main->name, "trax_main");
  EXPECT_EQ(map.symbolAt(0x0fff), nullptr); // below .text
}

TEST(SourceLookups, LineToAddressesAndBack) {
  SourceMap map = SourceMap::fromFile(Seed);
  ASSERT_TRUE(map.hasDebugInfo()) << map.problem();
  std::vector<uint32_t> line2 = map.addresses("fault.cpp", 2);
  ASSERT_FALSE(line2.empty());
  EXPECT_EQ(line2.front(), 0x1000u);
  for (uint32_t a : map.addresses("fault.cpp", 5)) {
    auto frames = map.frames(a);
    ASSERT_FALSE(frames.empty());
    // Line 5's statements are trax_main's, possibly through inlined runtime code.
    EXPECT_EQ(frames.back().function, "trax_main");
  }
  EXPECT_FALSE(map.addresses("fault.cpp", 5).empty());
  EXPECT_TRUE(map.addresses("fault.cpp", 1000).empty());
  EXPECT_TRUE(map.addresses("ault.cpp", 2).empty()); // a suffix must start a path component
  EXPECT_TRUE(map.addresses("other.cpp", 2).empty());
}

TEST(SourceLookups, FramesCarryAnAbsolutePath) {
  SourceMap map = SourceMap::fromFile(Seed);
  auto frames = map.frames(0x1000);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_FALSE(frames[0].path.empty());
  EXPECT_EQ(frames[0].path.front(), '/');
  EXPECT_TRUE(frames[0].path.ends_with("/fault.cpp")) << frames[0].path;
}

TEST(SourceLookups, WithoutDebugInformationThereAreNoLines) {
  SourceMap map = SourceMap::fromFile(TRAX_FUZZ_CORPUS "/elf/mandelbrot-demo.elf");
  EXPECT_FALSE(map.hasDebugInfo());
  EXPECT_TRUE(map.addresses("mandelbrot.cpp", 1).empty());
  EXPECT_EQ(map.symbolAt(0x1000), nullptr); // the builder's ELF has no symbol table
}

TEST(SourceLookups, JunkHasNeitherSymbolsNorLines) {
  const uint8_t junk[] = {'j', 'u', 'n', 'k'};
  SourceMap map = SourceMap::fromImage(junk, "junk.bin");
  EXPECT_EQ(map.symbolAt(0x1000), nullptr);
  EXPECT_TRUE(map.addresses("x.cpp", 1).empty());
  EXPECT_FALSE(map.hasDebugInfo());
}

} // namespace
