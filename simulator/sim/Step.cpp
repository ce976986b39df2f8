// step(): one instruction at a time over the same semantics (Semantics.def) as
// the fast interpreter; used to resolve sync operations serially and by the
// cycle-level model.
#include "trax/Format.h"
#include "trax/sim/FloatOps.h"
#include "trax/sim/Thread.h"

#include <atomic>
#include <cstring>

namespace trax::sim {

const char *faultKindName(FaultKind kind) {
  switch (kind) {
  case FaultKind::IllegalInstruction:
    return "illegal instruction";
  case FaultKind::MissingFeature:
    return "instruction needs a chip feature that is off (run with --fma)";
  case FaultKind::LocalOutOfRange:
    return "local store access out of range";
  case FaultKind::LocalMisaligned:
    return "misaligned local store access";
  case FaultKind::GlobalOutOfRange:
    return "global memory access out of range";
  case FaultKind::StackOverflow:
    return "stack overflow";
  case FaultKind::JumpOutsideText:
    return "jump outside .text";
  case FaultKind::DivisionByZero:
    return "integer division by zero";
  case FaultKind::BadGlobalRegister:
    return "global register or semaphore number out of range";
  case FaultKind::SemaphoreNotHeld:
    return "release of a semaphore that is not held";
  case FaultKind::PrintError:
    return "bad print";
  case FaultKind::Deadlock:
    return "deadlock";
  case FaultKind::InstructionLimit:
    return "instruction limit reached (--max-instructions)";
  case FaultKind::CycleLimit:
    return "cycle limit reached (--max-cycles)";
  }
  return "fault";
}

uint32_t seedRandom(uint64_t seed, uint32_t threadId) {
  // splitmix64 of (seed, thread id), so neighbouring threads get unrelated
  // sequences.
  uint64_t z = seed * 0x9e3779b97f4a7c15ull + threadId + 1;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  uint32_t s = static_cast<uint32_t>(z ^ (z >> 32));
  return s ? s : 0x6d2b79f5u;
}

FaultKind localFaultKind(uint32_t address, uint32_t size,
                         uint32_t localStoreSize) {
  if (address < LocalStoreBase || address > localStoreSize - size)
    return FaultKind::LocalOutOfRange;
  (void)size;
  return FaultKind::LocalMisaligned;
}

namespace {

// Reads a NUL-terminated string from the local store; false if it leaves the
// store.
bool readLocalString(const ThreadState &t, const ExecContext &ctx,
                     uint32_t address, std::string &out, uint32_t &badAddress) {
  out.clear();
  for (uint32_t a = address;; ++a) {
    if (a < LocalStoreBase || a >= ctx.localStoreSize) {
      badAddress = a;
      return false;
    }
    char c = static_cast<char>(t.local[a]);
    if (c == 0)
      return true;
    out += c;
  }
}

} // namespace

bool executePrint(ThreadState &t, const ExecContext &ctx,
                  uint32_t formatAddress, uint32_t argsAddress) {
  std::string format;
  uint32_t bad = 0;
  if (!readLocalString(t, ctx, formatAddress, format, bad)) {
    t.faultKind = FaultKind::LocalOutOfRange;
    t.faultAddress = bad;
    t.faultDetail = "reading the format string";
    return false;
  }
  try {
    t.output += formatPrint(
        format,
        [&](uint32_t index) -> uint32_t {
          uint32_t a = argsAddress + 4 * index;
          if (a < LocalStoreBase || a > ctx.localStoreSize - 4 || (a & 3)) {
            t.faultKind = localFaultKind(a, 4, ctx.localStoreSize);
            t.faultAddress = a;
            throw FormatError("reading argument word " + std::to_string(index));
          }
          uint32_t w;
          std::memcpy(&w, t.local + a, 4);
          return w;
        },
        [&](uint32_t address) {
          std::string s;
          uint32_t badA = 0;
          if (!readLocalString(t, ctx, address, s, badA)) {
            t.faultKind = FaultKind::LocalOutOfRange;
            t.faultAddress = badA;
            throw FormatError("reading a %s string");
          }
          return s;
        });
  } catch (const FormatError &e) {
    if (t.faultAddress == 0 && t.faultKind != FaultKind::LocalOutOfRange &&
        t.faultKind != FaultKind::LocalMisaligned)
      t.faultKind = FaultKind::PrintError;
    t.faultDetail = std::string(e.what()) + " (format \"" + format + "\")";
    return false;
  }
  return true;
}

StepResult step(ThreadState &t, const ExecContext &ctx, bool resolveSync) {
  const DecodedInsn *const code = ctx.code;
  const DecodedInsn *const pc = code + t.pc;
  const DecodedInsn *const I = pc;
  uint32_t *const R = t.regs;
  uint8_t *const L = t.local;
  uint32_t *const G = ctx.globalMemory;
  const uint32_t localLimit = ctx.localStoreSize - LocalStoreBase;
  const uint32_t textBytes = 4 * ctx.textWords;
  const uint64_t globalWords = ctx.globalWords;
  if (!resolveSync)
    ++t.executed;

#define PC_BYTES (ctx.textBase + 4u * t.pc)
#define FAULT(kind, addr)                                                      \
  do {                                                                         \
    t.faultKind = (kind);                                                      \
    t.faultAddress = (addr);                                                   \
    return StepResult::Fault;                                                  \
  } while (0)
#define BRANCH(cond)                                                           \
  do {                                                                         \
    if (cond) {                                                                \
      t.pc += IMM;                                                             \
      return StepResult::Next;                                                 \
    }                                                                          \
  } while (0)
#define JAL()                                                                  \
  do {                                                                         \
    WRD(PC_BYTES + 4);                                                         \
    t.pc += IMM;                                                               \
    return StepResult::Next;                                                   \
  } while (0)
#define JALR(target)                                                           \
  do {                                                                         \
    uint32_t target_ = (target), offset_ = target_ - ctx.textBase;             \
    if (offset_ >= textBytes || (offset_ & 3))                                 \
      FAULT(FaultKind::JumpOutsideText, target_);                              \
    WRD(PC_BYTES + 4);                                                         \
    t.pc = offset_ >> 2;                                                       \
    return StepResult::Next;                                                   \
  } while (0)
#define HALT() return StepResult::Halt
#define SYNC(body)                                                             \
  do {                                                                         \
    if (!resolveSync)                                                          \
      return StepResult::Sync;                                                 \
    body                                                                       \
  } while (0)
#define GREG                                                                   \
  (*({                                                                         \
    if (RS1 >= ctx.numGlobals)                                                 \
      FAULT(FaultKind::BadGlobalRegister, RS1);                                \
    &ctx.globalRegisters[RS1];                                                 \
  }))
#define BARRIER() return StepResult::BarrierWait
#define SEMACQ(n)                                                              \
  do {                                                                         \
    if ((n) >= ctx.numGlobals)                                                 \
      FAULT(FaultKind::BadGlobalRegister, (n));                                \
    return StepResult::SemAcquire;                                             \
  } while (0)
#define SEMREL(n)                                                              \
  do {                                                                         \
    if ((n) >= ctx.numGlobals)                                                 \
      FAULT(FaultKind::BadGlobalRegister, (n));                                \
    return StepResult::SemRelease;                                             \
  } while (0)
#define CLOCK() static_cast<uint32_t>(t.executed - 1)
#include "SemanticsBindings.inc"
#define PRINT(fmt, args)                                                       \
  do {                                                                         \
    if (!executePrint(t, ctx, (fmt), (args)))                                  \
      return StepResult::Fault;                                                \
  } while (0)

  switch (I->op) {
#define TRAX_EXEC(ENUM, BODY)                                                  \
  case static_cast<uint16_t>(isa::Op::ENUM): {                                 \
    BODY                                                                       \
  } break;
#include "trax/sim/Semantics.def"
#undef TRAX_EXEC
  case OpIllegal:
    FAULT(FaultKind::IllegalInstruction, PC_BYTES);
  case OpNoFeature:
    FAULT(FaultKind::MissingFeature, PC_BYTES);
  case OpBadTarget:
    t.pc = static_cast<uint32_t>(I->imm);
    FAULT(FaultKind::JumpOutsideText, I->aux);
  case OpEndOfText:
  default:
    FAULT(FaultKind::JumpOutsideText, PC_BYTES);
  }
  if (I->handlerIndex >= NumDecodedOps &&
      (R[2] < ctx.dataEnd || R[2] > ctx.localStoreSize))
    FAULT(FaultKind::StackOverflow, R[2]);
  ++t.pc;
  return StepResult::Next;
}

} // namespace trax::sim
