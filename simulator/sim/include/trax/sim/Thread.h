// The state of one simulated thread and the chip-wide context its instructions
// run in; shared by the fast interpreter, step() and (later) the cycle-level
// model.
#pragma once

#include "trax/sim/Decoded.h"
#include "trax/sim/Program.h"

#include <cstdint>
#include <string>

namespace trax::sim {

enum class FaultKind : uint8_t {
  IllegalInstruction,
  MissingFeature,
  LocalOutOfRange,
  LocalMisaligned,
  GlobalOutOfRange,
  StackOverflow,
  JumpOutsideText,
  DivisionByZero,
  BadGlobalRegister,
  SemaphoreNotHeld,
  PrintError,
  Deadlock,
  InstructionLimit,
  CycleLimit, // the cycle-level model's --max-cycles
};
const char *faultKindName(FaultKind kind);

enum class ThreadStatus : uint8_t {
  Runnable,
  SyncPending,
  BarrierWait,
  SemaphoreWait,
  Halted,
  Faulted
};

// Cache-line aligned: host workers run neighbouring threads at the same time.
struct alignas(64) ThreadState {
  uint32_t regs[NumRegisterSlots] =
      {};          // regs[SinkRegister] absorbs writes to r0
  uint32_t pc = 0; // index into the decoded program
  ThreadStatus status = ThreadStatus::Runnable;
  uint32_t id = 0, core = 0, l2 = 0;
  uint32_t randState = 1;
  uint64_t executed = 0; // instructions this thread has executed
  uint8_t *local = nullptr;
  std::string output; // printed bytes not yet written out
  // Set when status is Faulted (or for a deadlock/limit report made by the
  // scheduler).
  FaultKind faultKind{};
  uint32_t faultAddress = 0;
  std::string faultDetail;
};

// Everything an instruction may touch besides its thread.
struct ExecContext {
  const DecodedInsn *code =
      nullptr; // decoded .text, then OpEndOfText, then OpBadTarget records
  uint32_t textWords = 0;
  uint32_t textBase = 0;
  uint32_t localStoreSize = 0;
  uint32_t dataEnd = 0; // the stack may not go below this local address
  uint32_t *globalMemory =
      nullptr; // accessed through std::atomic_ref (relaxed)
  uint64_t globalWords = 0;
  uint32_t *globalRegisters =
      nullptr; // only touched in the serial sync resolution
  uint32_t numGlobals = 0;
};

// xorshift32; the state is never 0.
inline uint32_t nextRandom(uint32_t &state) {
  uint32_t x = state;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  state = x;
  return x;
}
// A float in [0, 1) from the top 24 bits of the next value, as bits.
inline uint32_t randomFloatBits(uint32_t &state) {
  float f = static_cast<float>(nextRandom(state) >> 8) * (1.0f / 16777216.0f);
  uint32_t b;
  __builtin_memcpy(&b, &f, 4);
  return b;
}
uint32_t seedRandom(uint64_t seed, uint32_t threadId);

// What executing one instruction did (step()).
enum class StepResult : uint8_t {
  Next,  // pc advanced
  Sync,  // a sync op: pc unchanged, the scheduler must resolve it (step with
         // resolve)
  Halt,  // pc unchanged, thread halted
  Fault, // pc unchanged, fault recorded in the thread
  BarrierWait,
  SemAcquire, // resolve mode: wants semaphore RS1
  SemRelease, // resolve mode: releases semaphore RS1
};

// Executes the instruction at t.pc (one instruction, any op). With resolveSync,
// a sync op's body runs (global registers are changed; barrier and semaphores
// are returned to the caller).
StepResult step(ThreadState &t, const ExecContext &ctx, bool resolveSync);

// The fast interpreter: runs t from t.pc for at most `budget` instructions over
// `code` (a copy of ctx.code with handlers linked, see linkHandlers), counting
// each executed record in its `count`. Returns how the slice ended (Next =
// budget used up).
StepResult runSlice(ThreadState &t, const ExecContext &ctx, uint64_t budget,
                    DecodedInsn *code);
// Fills in every record's handler address for runSlice.
void linkHandlers(DecodedInsn *code, size_t size);

// Helpers shared by both interpreters (slow paths).
FaultKind localFaultKind(uint32_t address, uint32_t size,
                         uint32_t localStoreSize);
bool executePrint(ThreadState &t, const ExecContext &ctx,
                  uint32_t formatAddress, uint32_t argsAddress);

} // namespace trax::sim
