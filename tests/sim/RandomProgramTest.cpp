// Random programs: never a host crash, and the fast interpreter and step() (the
// same Semantics.def through two different loops) agree on every register, pc,
// count and fault.
#include "TestUtil.h"

#include "trax/isa/Disassembler.h"

#include <gtest/gtest.h>

namespace trax::sim {
namespace {

using isa::Op;
using namespace reg;

struct Rng {
  uint64_t s;
  uint32_t next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<uint32_t>(s >> 32);
  }
};

// A random decodable non-synchronising instruction, biased towards small
// registers and in-range branch offsets so that programs run for a while.
uint32_t randomInsn(Rng &rng, int index,
                    int length) { // index counts from the first random word
  for (;;) {
    uint32_t w = rng.next();
    auto f = isa::decode(w);
    if (!f)
      continue;
    const isa::InsnInfo &i = isa::info(f->op);
    if (i.flags & isa::F_SYNC || i.feature != isa::Feature::BASE)
      continue;
    f->rd &= 15, f->rs1 &= 15, f->rs2 &= 15, f->rs3 &= 15;
    if (i.flags & isa::F_BRANCH || f->op == Op::JAL)
      f->imm = rng.next() % 5
                   ? 1 + static_cast<int32_t>(rng.next() % (length - index + 2))
                   : -static_cast<int32_t>(rng.next() %
                                           (index + 3)); // mostly forward
    if (i.flags & (isa::F_LOAD | isa::F_STORE)) {
      f->rs1 = sp; // near the stack top so that some accesses succeed
      f->imm = -static_cast<int32_t>(rng.next() % 64) * 4;
    }
    if (f->op == Op::PRINT)
      continue;
    return isa::encode(*f);
  }
}

struct Final {
  std::array<uint32_t, 64> regs{};
  uint32_t pc = 0;
  uint64_t executed = 0;
  bool faulted = false, halted = false;
  FaultKind kind{};
  std::string output;
};

TEST(RandomPrograms, FastInterpreterAndStepAgree) {
  Rng rng{42};
  int faults = 0, halts = 0, limits = 0;
  for (int p = 0; p < 2000; ++p) {
    const int length = 24 + static_cast<int>(rng.next() % 40);
    ProgramBuilder b;
    for (unsigned r = 4; r < 16; ++r)
      b.li(r, rng.next());
    for (int k = 0; k < length; ++k)
      b.word(randomInsn(rng, k, length));
    b.halt();
    ChipConfig chip = test::smallChip();
    chip.maxInstructions = 5000;
    chip.quantum = 777;

    // Fast interpreter, through the machine's rounds.
    auto fast = test::runProgram(b, chip);
    Final a;
    const ThreadState &ft = fast.thread();
    std::copy(ft.regs, ft.regs + 64, a.regs.begin());
    a.pc = ft.pc;
    a.executed = ft.executed;
    a.halted = ft.status == ThreadStatus::Halted;
    a.faulted = fast.result.fault.has_value();
    if (a.faulted)
      a.kind = fast.result.fault->kind;
    a.output = fast.output;

    // step(), one instruction at a time, on a fresh machine.
    Program prog = b.program();
    MemoryImage image;
    addFrameBuffer(image, 4, 4, 1);
    finishImage(image, chip.globalWords);
    Machine m(prog, chip, image);
    ThreadState t = m.thread(0);
    Final c;
    for (;;) {
      if (t.executed >= chip.maxInstructions) {
        c.faulted = true;
        c.kind = FaultKind::InstructionLimit;
        break;
      }
      StepResult r = step(t, m.context(), false);
      if (r == StepResult::Halt) {
        c.halted = true;
        break;
      }
      if (r == StepResult::Fault) {
        c.faulted = true;
        c.kind = t.faultKind;
        break;
      }
      ASSERT_EQ(r, StepResult::Next);
    }
    std::copy(t.regs, t.regs + 64, c.regs.begin());
    c.pc = t.pc;
    c.executed = t.executed;
    c.output = t.output;

    SCOPED_TRACE("program " + std::to_string(p));
    EXPECT_EQ(a.faulted, c.faulted);
    EXPECT_EQ(a.halted, c.halted);
    if (a.faulted && c.faulted)
      EXPECT_EQ(a.kind, c.kind) << fast.result.fault->message;
    EXPECT_EQ(a.regs, c.regs);
    EXPECT_EQ(a.pc, c.pc);
    EXPECT_EQ(a.executed, c.executed);
    EXPECT_EQ(a.output, c.output);
    faults += a.faulted && a.kind != FaultKind::InstructionLimit;
    limits += a.faulted && a.kind == FaultKind::InstructionLimit;
    halts += a.halted;
  }
  // The generator must exercise both endings, or the comparison proves little.
  EXPECT_GT(faults, 100);
  EXPECT_GT(halts, 100);
  std::printf(
      "random programs: %d faulted, %d halted, %d hit the instruction limit\n",
      faults, halts, limits);
}

TEST(RandomPrograms, RandomWordsNeverCrashTheHost) {
  Rng rng{7};
  for (int p = 0; p < 300; ++p) {
    ProgramBuilder b;
    for (int k = 0; k < 32; ++k)
      b.word(rng.next());
    ChipConfig chip = test::smallChip(1, 2);
    chip.maxInstructions = 2000;
    auto r = test::runProgram(b, chip);
    if (r.result.fault)
      EXPECT_FALSE(r.result.fault->message.empty());
  }
}

} // namespace
} // namespace trax::sim
