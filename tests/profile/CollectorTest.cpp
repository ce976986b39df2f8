// The profiler's collector and report on hand-made programs (ProgramBuilder, no
// DWARF): calls and returns give calling contexts, counts and cycles land on
// the right pc, the report and folded stacks add up, and a run on the
// functional Machine agrees with the simulator's own counts for 1 and 2 host
// threads.
#include "trax/profile/Collector.h"
#include "trax/profile/Profile.h"
#include "trax/sim/InstructionObserver.h"
#include "trax/sim/Machine.h"
#include "trax/sim/ProgramBuilder.h"

#include <gtest/gtest.h>

#include <map>

using namespace trax;
using namespace trax::sim;
using profile::Collector;

namespace {

// entry: two calls of f from two call sites, then halt. f: one add and a
// return.
//   0 jal ra, f   1 jal ra, f   2 halt   3 addi a0, a0, 1   4 jalr zero, ra, 0
Program twoCalls() {
  ProgramBuilder b;
  auto f = b.newLabel();
  b.jal(reg::ra, f);
  b.jal(reg::ra, f);
  b.halt();
  b.bind(f);
  b.i(isa::Op::ADDI, reg::a0, reg::a0, 1);
  b.i(isa::Op::JALR, reg::zero, reg::ra, 0);
  return b.program("two-calls");
}

// Runs `program` on `tps` threads with a collector attached.
RunResult runProfiled(const Program &program, Collector &c, uint32_t tps,
                      unsigned host) {
  ChipConfig chip;
  chip.tms = 1;
  chip.tps = tps;
  chip.hostThreads = host;
  MemoryImage image;
  addFrameBuffer(image, 4, 4, chip.tms);
  finishImage(image, chip.globalWords);
  Machine m(program, chip, image);
  m.setObserver(&c);
  return m.run([](std::string_view) {});
}

std::map<std::pair<std::vector<uint32_t>, uint32_t>, uint64_t>
byChain(const Collector &c) {
  std::map<std::pair<std::vector<uint32_t>, uint32_t>, uint64_t> out;
  for (const profile::Sample &s : c.samples())
    out[{c.callChain(s.context), s.pc}] += s.instructions;
  return out;
}

TEST(ProfileCollector, CallsAndReturnsMakeOneContextPerCallSite) {
  Program p = twoCalls();
  Collector c(decodeProgram(p, false), static_cast<uint32_t>(p.text.size()),
              false);
  RunResult r = runProfiled(p, c, 3, 1);
  ASSERT_FALSE(r.fault);
  EXPECT_EQ(r.stats.instructions, 3u * 7);
  auto counts = byChain(c);
  using Key = std::pair<std::vector<uint32_t>, uint32_t>;
  std::map<Key, uint64_t> expected = {
      {{{}, 0}, 3},  {{{}, 1}, 3},
      {{{}, 2}, 3},                  // entry context: both calls and the halt
      {{{0}, 3}, 3}, {{{0}, 4}, 3},  // f called from word 0
      {{{1}, 3}, 3}, {{{1}, 4}, 3}}; // f called from word 1
  EXPECT_EQ(counts, expected);
}

TEST(ProfileCollector, SameCountsForOneAndTwoHostThreads) {
  Program p = twoCalls();
  Collector one(decodeProgram(p, false), static_cast<uint32_t>(p.text.size()),
                false);
  Collector two(decodeProgram(p, false), static_cast<uint32_t>(p.text.size()),
                false);
  runProfiled(p, one, 8, 1);
  runProfiled(p, two, 8, 2);
  EXPECT_EQ(byChain(one), byChain(two));
}

TEST(ProfileCollector, CyclesAreTheGapsBetweenAThreadsIssues) {
  Program p = twoCalls();
  Collector c(decodeProgram(p, false), static_cast<uint32_t>(p.text.size()),
              true);
  c.begin(1, 2);
  ThreadState t0, t1;
  t0.id = 0, t1.id = 1;
  // Thread 0 issues word 0 at cycle 0 (1 cycle), word 3 at cycle 4 (a 3-cycle
  // stall + issue).
  t0.pc = 3, c.executed(0, t0, 0, 0);
  t0.pc = 4, c.executed(0, t0, 3, 4);
  // Thread 1 issues word 0 at cycle 2: cycles 0..2 are its.
  t1.pc = 3, c.executed(0, t1, 0, 2);
  std::map<std::pair<uint32_t, uint32_t>, std::pair<uint64_t, uint64_t>> got;
  for (const profile::Sample &s : c.samples())
    got[{static_cast<uint32_t>(c.callChain(s.context).size()), s.pc}] = {
        s.instructions, s.cycles};
  std::map<std::pair<uint32_t, uint32_t>, std::pair<uint64_t, uint64_t>>
      expected = {{{0, 0}, {2, 1 + 3}}, {{1, 3}, {1, 4}}};
  EXPECT_EQ(got, expected);
}

TEST(ProfileReport, WithoutDebugInformationFramesAreAddressesAndStacksAddUp) {
  Program p = twoCalls();
  Collector c(decodeProgram(p, false), static_cast<uint32_t>(p.text.size()),
              false);
  runProfiled(p, c, 2, 1);
  profile::ProfileInput in;
  in.program = "two-calls";
  in.textBase = p.textBase;
  in.textWords = static_cast<uint32_t>(p.text.size());
  in.collector = &c;
  profile::Profile prof = profile::Profile::build(in);
  EXPECT_FALSE(prof.debugInfo);
  EXPECT_NE(prof.note.find("trax-cc -g"), std::string::npos) << prof.note;
  EXPECT_EQ(prof.totals.instructions, 14u);
  // No symbols either: each pc is its own frame, named by address; f's two
  // words differ.
  std::map<std::string, uint64_t> folded(prof.folded.begin(),
                                         prof.folded.end());
  EXPECT_EQ(folded["0x00001000;0x0000100c"], 2u);
  EXPECT_EQ(folded["0x00001004;0x00001010"], 2u);
  EXPECT_EQ(folded["0x00001008"], 2u);
  uint64_t sum = 0;
  for (const auto &[stack, w] : prof.folded)
    sum += w;
  EXPECT_EQ(sum, prof.totals.instructions);
  EXPECT_EQ(profile::foldedText(prof).find("0x00001000;0x0000100c 2\n") !=
                std::string::npos,
            true);
}

} // namespace
