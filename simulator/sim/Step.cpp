// step(): one instruction at a time over the same semantics (Semantics.def) as
// the fast interpreter; used to resolve sync operations serially and by the
// cycle-level model.
#include "trax/Format.h"
#include "trax/sim/FloatOps.h"
#include "trax/sim/StepInline.h"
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
  return resolveSync ? stepInline<true>(t, ctx) : stepInline<false>(t, ctx);
}

} // namespace trax::sim
