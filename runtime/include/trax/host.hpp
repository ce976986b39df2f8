// The --host implementation of the TRaX operations: the same API as on TRaX,
// run natively by host threads (one per simulated thread) over the same
// global-memory image that trax-sim builds. Implemented in runtime/host
// (library trax_host), linked by `trax-cc --host`.
#pragma once

#include <cstdint>

namespace trax::host {
// The global-memory image, word-addressed; set up by the host runtime before
// trax_main runs.
extern uint32_t *memory;
extern uint32_t memoryWords;

// Report a faulting access like trax-sim does, then stop the program (exit
// status 1).
[[noreturn]] void fault(const char *what, int64_t address);

TRAX_ALWAYS_INLINE uint32_t *word(int address) {
  if (static_cast<uint32_t>(address) >= memoryWords) [[unlikely]]
    fault("global memory access out of range", address);
  return memory + static_cast<uint32_t>(address);
}

int threadId();
int coreId();
int l2Id();
float rand();
unsigned clock();
int atomicAdd(int reg, int delta);
int incReset(int reg, int limit);
int regRead(int reg);
void regSet(int reg, int value);
void barrier();
void semAcquire(int sem);
void semRelease(int sem);
void printInt(int value);
void printFloat(float value);
// `strings` holds the %s arguments: a word that is a string argument is an
// index into it.
void print(const char *format, const uint32_t *words, int count,
           const char *const *strings);
float rsqrt(float x);
} // namespace trax::host

TRAX_ALWAYS_INLINE int loadi(int base, int offset = 0) {
  return static_cast<int>(
      __atomic_load_n(trax::host::word(base + offset), __ATOMIC_RELAXED));
}
TRAX_ALWAYS_INLINE float loadf(int base, int offset = 0) {
  return __builtin_bit_cast(
      float,
      __atomic_load_n(trax::host::word(base + offset), __ATOMIC_RELAXED));
}
TRAX_ALWAYS_INLINE void storei(int value, int base, int offset = 0) {
  __atomic_store_n(trax::host::word(base + offset),
                   static_cast<uint32_t>(value), __ATOMIC_RELAXED);
}
TRAX_ALWAYS_INLINE void storef(float value, int base, int offset = 0) {
  __atomic_store_n(trax::host::word(base + offset),
                   __builtin_bit_cast(uint32_t, value), __ATOMIC_RELAXED);
}

TRAX_ALWAYS_INLINE int atomicinc(int reg) {
  return trax::host::atomicAdd(reg, 1);
}
TRAX_ALWAYS_INLINE int atomicdec(int reg) {
  return trax::host::atomicAdd(reg, -1);
}
TRAX_ALWAYS_INLINE int atomicadd(int reg, int value) {
  return trax::host::atomicAdd(reg, value);
}
TRAX_ALWAYS_INLINE int global_reg_read(int reg) {
  return trax::host::regRead(reg);
}
TRAX_ALWAYS_INLINE void global_reg_set(int reg, int value) {
  trax::host::regSet(reg, value);
}

TRAX_ALWAYS_INLINE int trax_getid(int which) {
  return which == 1   ? trax::host::threadId()
         : which == 2 ? trax::host::coreId()
         : which == 3 ? trax::host::l2Id()
                      : 0;
}
TRAX_ALWAYS_INLINE float trax_rand() { return trax::host::rand(); }
TRAX_ALWAYS_INLINE unsigned trax_clock() { return trax::host::clock(); }

TRAX_ALWAYS_INLINE int trax_inc_reset(int reg, int limit = 0) {
  return trax::host::incReset(reg, limit);
}
TRAX_ALWAYS_INLINE void trax_barrier(int = 0) { trax::host::barrier(); }
TRAX_ALWAYS_INLINE void trax_semacq(int sem) { trax::host::semAcquire(sem); }
TRAX_ALWAYS_INLINE void trax_semrel(int sem) { trax::host::semRelease(sem); }

TRAX_ALWAYS_INLINE void trax_printi(int value) { trax::host::printInt(value); }
TRAX_ALWAYS_INLINE void trax_printf(float value) {
  trax::host::printFloat(value);
}

TRAX_ALWAYS_INLINE float invsqrt(float x) { return trax::host::rsqrt(x); }
TRAX_ALWAYS_INLINE float trax_rcp(float x) { return 1.0f / x; }
