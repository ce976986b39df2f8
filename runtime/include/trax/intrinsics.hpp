// The TRaX machine operations behind trax.hpp's simtrax-compatible API.
//
// On TRaX (trax-cc without --host) every operation is ordinary IR the optimiser
// understands: global memory is address space 1 and the global registers
// address space 2 (pointers hold 4 x the word address, docs/isa.md "Memory"),
// atomics are atomicrmw, and the rest are calls to the reserved __trax_*
// functions that the backend turns into single instructions (docs/backend.md).
// With --host (TRAX_HOST defined) the same functions run natively on the host
// runtime (runtime/host), which shares the simulator's global-memory image.
#pragma once

#include "trax/slots.h"

#ifndef TRAX_ALWAYS_INLINE
#define TRAX_ALWAYS_INLINE inline __attribute__((always_inline))
#endif

#ifdef TRAX_HOST
#include "trax/host.hpp"
#else

extern "C" {
// Lowered to one instruction each by the TRaX backend; never real calls.
void __trax_barrier(void);
void __trax_semacq(int sem);
void __trax_semrel(int sem);
int __trax_threadid(void) __attribute__((const));
int __trax_coreid(void) __attribute__((const));
int __trax_l2id(void) __attribute__((const));
float __trax_rand(void);
unsigned __trax_clock(void);
void __trax_printi(int value);
void __trax_printf(float value);
void __trax_print(const char *format, const unsigned *words);
float __trax_rsqrt(float x) __attribute__((const));
float __trax_rcp(float x) __attribute__((const));
int __trax_gincreset(int reg, int limit);
[[noreturn]] void __trax_halt(void);
}

namespace trax::detail {
using GlobalWord = __attribute__((address_space(1))) int;
using GlobalFloat = __attribute__((address_space(1))) float;
using GlobalRegister = __attribute__((address_space(2))) int;

// Global-memory and global-register pointers hold 4 x the word address.
TRAX_ALWAYS_INLINE GlobalWord *globalWord(int address) {
  return reinterpret_cast<GlobalWord *>(static_cast<unsigned>(address) * 4u);
}
TRAX_ALWAYS_INLINE GlobalFloat *globalFloat(int address) {
  return reinterpret_cast<GlobalFloat *>(static_cast<unsigned>(address) * 4u);
}
TRAX_ALWAYS_INLINE GlobalRegister *globalRegister(int reg) {
  return reinterpret_cast<GlobalRegister *>(static_cast<unsigned>(reg) * 4u);
}
} // namespace trax::detail

// --- Global memory (word addresses) ---
TRAX_ALWAYS_INLINE int loadi(int base, int offset = 0) {
  return *trax::detail::globalWord(base + offset);
}
TRAX_ALWAYS_INLINE float loadf(int base, int offset = 0) {
  return *trax::detail::globalFloat(base + offset);
}
TRAX_ALWAYS_INLINE void storei(int value, int base, int offset = 0) {
  *trax::detail::globalWord(base + offset) = value;
}
TRAX_ALWAYS_INLINE void storef(float value, int base, int offset = 0) {
  *trax::detail::globalFloat(base + offset) = value;
}

// --- Global registers (sequentially consistent atomics) ---
TRAX_ALWAYS_INLINE int atomicinc(int reg) {
  return __atomic_fetch_add(trax::detail::globalRegister(reg), 1,
                            __ATOMIC_SEQ_CST);
}
TRAX_ALWAYS_INLINE int atomicdec(int reg) {
  return __atomic_fetch_sub(trax::detail::globalRegister(reg), 1,
                            __ATOMIC_SEQ_CST);
}
TRAX_ALWAYS_INLINE int atomicadd(int reg, int value) {
  return __atomic_fetch_add(trax::detail::globalRegister(reg), value,
                            __ATOMIC_SEQ_CST);
}
TRAX_ALWAYS_INLINE int global_reg_read(int reg) {
  return __atomic_load_n(trax::detail::globalRegister(reg), __ATOMIC_SEQ_CST);
}
TRAX_ALWAYS_INLINE void global_reg_set(int reg, int value) {
  __atomic_store_n(trax::detail::globalRegister(reg), value, __ATOMIC_SEQ_CST);
}

// --- Thread information ---
// simtrax: trax_getid(1) thread, (2) core (TM), (3) L2.
TRAX_ALWAYS_INLINE int trax_getid(int which) {
  return which == 1   ? __trax_threadid()
         : which == 2 ? __trax_coreid()
         : which == 3 ? __trax_l2id()
                      : 0;
}
TRAX_ALWAYS_INLINE float trax_rand() { return __trax_rand(); }
TRAX_ALWAYS_INLINE unsigned trax_clock() { return __trax_clock(); }

// --- Synchronisation ---
// Returns the old value of global register `reg` and increments it, wrapping to
// 0 when it reaches `limit` (unsigned; 0 = never wraps, which is what simtrax's
// one-argument form did for every practical count).
TRAX_ALWAYS_INLINE int trax_inc_reset(int reg, int limit = 0) {
  return __trax_gincreset(reg, limit);
}
// simtrax passed a register number; a TRaX barrier is chip-wide and needs none.
TRAX_ALWAYS_INLINE void trax_barrier(int = 0) { __trax_barrier(); }
TRAX_ALWAYS_INLINE void trax_semacq(int sem) { __trax_semacq(sem); }
TRAX_ALWAYS_INLINE void trax_semrel(int sem) { __trax_semrel(sem); }

// --- Debug output ---
TRAX_ALWAYS_INLINE void trax_printi(int value) { __trax_printi(value); }
TRAX_ALWAYS_INLINE void trax_printf(float value) { __trax_printf(value); }
namespace trax::detail {
TRAX_ALWAYS_INLINE void printWords(const char *format, const unsigned *words,
                                   int) {
  __trax_print(format, words);
}
} // namespace trax::detail

// --- Special functions with single instructions ---
TRAX_ALWAYS_INLINE float invsqrt(float x) { return __trax_rsqrt(x); }
TRAX_ALWAYS_INLINE float trax_rcp(float x) { return __trax_rcp(x); }

#endif // TRAX_HOST
