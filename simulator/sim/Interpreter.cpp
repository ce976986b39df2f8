// The fast interpreter: threaded code over pre-decoded records (GCC labels as
// values), one copy of every handler plus a stack-checked copy for instructions
// that write sp.
#include "trax/Format.h"
#include "trax/sim/FloatOps.h"
#include "trax/sim/Thread.h"

#include <atomic>
#include <cstring>

namespace trax::sim {

namespace {
const void *const *handlerTable = nullptr;
} // namespace

StepResult runSlice(ThreadState &t, const ExecContext &ctx, uint64_t budget,
                    DecodedInsn *code) {
  static const void *const handlers[2 * NumDecodedOps] = {
#define TRAX_INSN(ENUM, ...) &&L_##ENUM,
#include "trax/Instructions.inc"
#undef TRAX_INSN
      &&L_Illegal, &&L_NoFeature, &&L_BadTarget, &&L_EndOfText,
#define TRAX_INSN(ENUM, ...) &&S_##ENUM,
#include "trax/Instructions.inc"
#undef TRAX_INSN
      &&L_Illegal, &&L_NoFeature, &&L_BadTarget, &&L_EndOfText,
  };

  if (__builtin_expect(code == nullptr,
                       0)) { // linkHandlers() asks for the label addresses
    handlerTable = handlers;
    return StepResult::Next;
  }
  DecodedInsn *pc = code + t.pc;
  uint32_t *const R = t.regs;
  uint8_t *const L = t.local;
  uint32_t *const G = ctx.globalMemory;
  const uint64_t globalWords = ctx.globalWords;
  const uint32_t localLimit = ctx.localStoreSize - LocalStoreBase;
  const uint32_t textBytes = 4 * ctx.textWords;
  uint64_t left = budget;
  StepResult result = StepResult::Next;

#define DISPATCH()                                                             \
  do {                                                                         \
    if (__builtin_expect(__builtin_sub_overflow(left, 1, &left),               \
                         0)) /* one sub + jb */                                \
      goto budget_used;                                                        \
    ++pc->count;                                                               \
    goto * pc->handler;                                                        \
  } while (0)
#define PC_BYTES (ctx.textBase + 4u * static_cast<uint32_t>(pc - code))
#define FAULT(kind, addr)                                                      \
  do {                                                                         \
    t.faultKind = (kind);                                                      \
    t.faultAddress = (addr);                                                   \
    result = StepResult::Fault;                                                \
    goto out;                                                                  \
  } while (0)
#define BRANCH(cond)                                                           \
  do {                                                                         \
    if (cond) {                                                                \
      pc += IMM;                                                               \
      DISPATCH();                                                              \
    }                                                                          \
  } while (0)
#define JAL()                                                                  \
  do {                                                                         \
    WRD(PC_BYTES + 4);                                                         \
    pc += IMM;                                                                 \
    DISPATCH();                                                                \
  } while (0)
#define JALR(target)                                                           \
  do {                                                                         \
    uint32_t target_ = (target), offset_ = target_ - ctx.textBase;             \
    if (__builtin_expect(offset_ >= textBytes || (offset_ & 3), 0))            \
      FAULT(FaultKind::JumpOutsideText, target_);                              \
    WRD(PC_BYTES + 4);                                                         \
    pc = code + (offset_ >> 2);                                                \
    DISPATCH();                                                                \
  } while (0)
#define HALT()                                                                 \
  do {                                                                         \
    result = StepResult::Halt;                                                 \
    goto out;                                                                  \
  } while (0)
#define SYNC(body)                                                             \
  do {                                                                         \
    result = StepResult::Sync;                                                 \
    goto out;                                                                  \
  } while (0)
#define CLOCK() static_cast<uint32_t>(t.executed + (budget - left) - 1)
#include "trax/sim/SemanticsBindings.inc"
#define PRINT(fmt, args)                                                       \
  do {                                                                         \
    if (!executePrint(t, ctx, (fmt), (args))) {                                \
      result = StepResult::Fault;                                              \
      goto out;                                                                \
    }                                                                          \
  } while (0)

  DISPATCH();

#define TRAX_EXEC(ENUM, BODY)                                                  \
  L_##ENUM : {                                                                 \
    const DecodedInsn *I = pc;                                                 \
    BODY                                                                       \
  }                                                                            \
  ++pc;                                                                        \
  DISPATCH();                                                                  \
  S_##ENUM : {                                                                 \
    const DecodedInsn *I = pc;                                                 \
    BODY                                                                       \
  }                                                                            \
  if (R[2] < ctx.dataEnd || R[2] > ctx.localStoreSize)                         \
    FAULT(FaultKind::StackOverflow, R[2]);                                     \
  ++pc;                                                                        \
  DISPATCH();
#include "trax/sim/Semantics.def"
#undef TRAX_EXEC

L_Illegal:
  FAULT(FaultKind::IllegalInstruction, PC_BYTES);
L_NoFeature:
  FAULT(FaultKind::MissingFeature, PC_BYTES);
L_BadTarget: {
  const DecodedInsn *I = pc;
  pc = code + I->imm; // report the branch, not the stand-in record
  FAULT(FaultKind::JumpOutsideText, I->aux);
}
L_EndOfText:
  FAULT(FaultKind::JumpOutsideText, PC_BYTES);

budget_used:
  left = 0; // the failed subtraction wrapped it
out:
  t.pc = static_cast<uint32_t>(pc - code);
  t.executed += budget - left;
  return result;
}

void linkHandlers(DecodedInsn *code, size_t size) {
  if (!handlerTable) {
    ThreadState t;
    ExecContext ctx;
    runSlice(t, ctx, 0, nullptr);
  }
  for (size_t k = 0; k < size; ++k)
    code[k].handler = handlerTable[code[k].handlerIndex];
}

} // namespace trax::sim
