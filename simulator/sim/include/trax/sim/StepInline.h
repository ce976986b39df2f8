// step() as an inline template (docs/timing.md "Speed"): the cycle-level model
// executes one instruction per issue and inlines it into its issue path;
// Step.cpp's step() is this too. The semantics are Semantics.def, shared with
// the fast interpreter. ResolveSync: a sync op's body runs (the serial
// resolution).
#pragma once

#include "trax/Format.h"
#include "trax/sim/FloatOps.h"
#include "trax/sim/Thread.h"

#include <atomic>
#include <cstring>

namespace trax::sim {

template <bool ResolveSync>
[[gnu::always_inline]] inline StepResult stepInline(ThreadState &t,
                                                    const ExecContext &ctx) {
  const DecodedInsn *const code = ctx.code;
  const DecodedInsn *const pc = code + t.pc;
  const DecodedInsn *const I = pc;
  uint32_t *const R = t.regs;
  uint8_t *const L = t.local;
  uint32_t *const G = ctx.globalMemory;
  const uint32_t localLimit = ctx.localStoreSize - LocalStoreBase;
  const uint32_t textBytes = 4 * ctx.textWords;
  const uint64_t globalWords = ctx.globalWords;
  if constexpr (!ResolveSync)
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
    if constexpr (!ResolveSync)                                                \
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
#include "trax/sim/SemanticsBindings.inc"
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
#undef PC_BYTES
#undef FAULT
#undef BRANCH
#undef JAL
#undef JALR
#undef HALT
#undef SYNC
#undef GREG
#undef BARRIER
#undef SEMACQ
#undef SEMREL
#undef CLOCK
#undef PRINT
#undef RS1
#undef RS2
#undef RS3
#undef IMM
#undef F1
#undef F2
#undef WRD
#undef WFD
#undef LOAD_LOCAL
#undef STORE_LOCAL
#undef LOAD_GLOBAL
#undef STORE_GLOBAL
#undef THREAD_ID
#undef CORE_ID
#undef L2_ID
#undef RAND
#undef PRINT_INT
#undef PRINT_FLOAT

} // namespace trax::sim
