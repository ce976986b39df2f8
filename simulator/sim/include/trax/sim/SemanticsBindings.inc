// Operand and memory bindings for Semantics.def shared by the two execution loops
// (Interpreter.cpp's threaded code and Step.cpp's one-instruction step). Include inside the loop
// function after defining FAULT(kind, addr); it expects R (registers), I (the decoded
// instruction), L (local store bytes), G (global words), globalWords, localLimit, ctx and t.
// Control flow, sync and the clock differ between the loops and stay with each loop.
#define RS1 (R[I->rs1])
#define RS2 (R[I->rs2])
#define RS3 (R[I->rs3])
#define IMM (I->imm)
#define F1 asFloat(RS1)
#define F2 asFloat(RS2)
#define WRD(v) (R[I->rd] = static_cast<uint32_t>(v))
#define WFD(f) WRD(canonical(f))
#define LOAD_LOCAL(T, addr)                                                    \
  ({                                                                           \
    uint32_t a_ = (addr);                                                      \
    if (__builtin_expect(a_ - LocalStoreBase > localLimit - sizeof(T) ||       \
                             (a_ & (sizeof(T) - 1)),                           \
                         0))                                                   \
      FAULT(localFaultKind(a_, sizeof(T), ctx.localStoreSize), a_);            \
    T v_;                                                                      \
    std::memcpy(&v_, L + a_, sizeof(T));                                       \
    v_;                                                                        \
  })
#define STORE_LOCAL(T, addr, value)                                            \
  do {                                                                         \
    uint32_t a_ = (addr);                                                      \
    if (__builtin_expect(a_ - LocalStoreBase > localLimit - sizeof(T) ||       \
                             (a_ & (sizeof(T) - 1)),                           \
                         0))                                                   \
      FAULT(localFaultKind(a_, sizeof(T), ctx.localStoreSize), a_);            \
    T v_ = (value);                                                            \
    std::memcpy(L + a_, &v_, sizeof(T));                                       \
  } while (0)
#define LOAD_GLOBAL(addr)                                                      \
  ({                                                                           \
    uint32_t a_ = (addr);                                                      \
    if (__builtin_expect(a_ >= globalWords, 0))                                \
      FAULT(FaultKind::GlobalOutOfRange, a_);                                  \
    std::atomic_ref<uint32_t>(G[a_]).load(std::memory_order_relaxed);          \
  })
#define STORE_GLOBAL(addr, value)                                              \
  do {                                                                         \
    uint32_t a_ = (addr);                                                      \
    if (__builtin_expect(a_ >= globalWords, 0))                                \
      FAULT(FaultKind::GlobalOutOfRange, a_);                                  \
    std::atomic_ref<uint32_t>(G[a_]).store((value),                            \
                                           std::memory_order_relaxed);         \
  } while (0)
#define THREAD_ID (t.id)
#define CORE_ID (t.core)
#define L2_ID (t.l2)
#define RAND() randomFloatBits(t.randState)
#define PRINT_INT(v) (t.output += formatPrintInt(static_cast<int32_t>(v)))
#define PRINT_FLOAT(v) (t.output += formatPrintFloat(asFloat(v)))
