// rand and srand for TRaX code and --host builds alike. rand() draws from the
// TRaX thread's hardware generator (trax_rand, seeded per thread by trax-sim
// --seed; --host emulates it bit for bit) until the thread calls srand(seed);
// from then on it is a software generator (PCG32) seeded by `seed`, so a
// thread that seeds gets the same sequence on every run, chip and build.
// Each thread has its own copy of this state (globals live in the local store).
#include "trax/intrinsics.hpp"

#include "CFunction.h"

// --host: one state per host thread (the host runtime's threads stand for TRaX
// threads; docs/runtime.md "Standard library" says what that means for srand).
#ifdef TRAX_HOST
#define TRAX_THREAD_STATE thread_local
#else
#define TRAX_THREAD_STATE
#endif

namespace {
TRAX_THREAD_STATE bool seeded = false;
TRAX_THREAD_STATE unsigned long long state = 0;
constexpr unsigned long long multiplier = 6364136223846793005ull;
constexpr unsigned long long increment = 1442695040888963407ull;

unsigned next32() {
  unsigned long long old = state;
  state = old * multiplier + increment;
  unsigned xorshifted = static_cast<unsigned>(((old >> 18u) ^ old) >> 27u);
  unsigned rot = static_cast<unsigned>(old >> 59u);
  return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

// 24 random bits of one hardware draw (trax_rand is k * 2^-24, k < 2^24).
unsigned hardwareBits() {
  return static_cast<unsigned>(trax_rand() * 16777216.0f);
}
} // namespace

// RAND_MAX is 2^31 - 1 (the C library headers' value).
TRAX_C_FUNCTION(int, rand, ()) {
  if (seeded)
    return static_cast<int>(next32() >> 1);
  return static_cast<int>(((hardwareBits() << 7) ^ hardwareBits()) &
                          0x7fffffffu);
}

TRAX_C_FUNCTION(void, srand, (unsigned seed)) {
  seeded = true;
  state = 0;
  next32();
  state += seed;
  next32();
}
