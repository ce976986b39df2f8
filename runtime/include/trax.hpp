// The TRaX runtime: source compatible with simtrax's trax.hpp (loadi, storef,
// atomicinc, GetXRes, trax_printf, ... and trax_main as the entry point), plus
// printf without doubles, single-precision math and the modern API in namespace
// trax (trax/geometry.hpp). Built for TRaX by `trax-cc` and natively by
// `trax-cc --host` (TRAX_HOST defined).
#ifndef TRAX_HPP
#define TRAX_HPP

#ifndef __cplusplus
#error "trax.hpp is C++: compile this file as C++ (.cpp), or use only the C headers (stdio.h, math.h, ...) from C"
#else

#include "trax/intrinsics.hpp"
#include "trax/math.hpp"
#include "trax/print.hpp"
#include "trax/simtrax.hpp"
#include "trax/slots.h"

// The program's entry point, run by every thread (C linkage: the start-up code
// calls it).
extern "C" void trax_main();

// simtrax's barrier: bumps global register `reg` (returning its old value) and
// waits for every running thread.
TRAX_ALWAYS_INLINE int barrier(int reg) {
  int old = trax_inc_reset(reg);
  trax_barrier(reg);
  return old;
}

// Header slots of global memory (docs/isa.md "Global-memory layout").
TRAX_ALWAYS_INLINE int GetXRes() { return loadi(0, TRAX_XRES); }
TRAX_ALWAYS_INLINE int GetYRes() { return loadi(0, TRAX_YRES); }
TRAX_ALWAYS_INLINE float GetInvXRes() { return loadf(0, TRAX_INV_XRES); }
TRAX_ALWAYS_INLINE float GetInvYRes() { return loadf(0, TRAX_INV_YRES); }
TRAX_ALWAYS_INLINE int GetFrameBuffer() { return loadi(0, TRAX_START_FB); }
TRAX_ALWAYS_INLINE int GetBVH() { return loadi(0, TRAX_START_SCENE); }
TRAX_ALWAYS_INLINE int GetMaterials() { return loadi(0, TRAX_START_MATLS); }
TRAX_ALWAYS_INLINE int GetNumMaterials() { return loadi(0, TRAX_NUM_MATLS); }
TRAX_ALWAYS_INLINE int GetCamera() { return loadi(0, TRAX_START_CAMERA); }
TRAX_ALWAYS_INLINE int GetBackground() { return loadi(0, TRAX_START_BG); }
TRAX_ALWAYS_INLINE int GetLight() { return loadi(0, TRAX_START_LIGHT); }
TRAX_ALWAYS_INLINE int GetStartTriangles() {
  return loadi(0, TRAX_START_TRIANGLES);
}
TRAX_ALWAYS_INLINE int GetNumTriangles() {
  return loadi(0, TRAX_NUM_TRIANGLES);
}
TRAX_ALWAYS_INLINE int GetNumTMs() { return loadi(0, TRAX_NUM_TMS); }

TRAX_ALWAYS_INLINE int GetThreadID() { return trax_getid(1); }
TRAX_ALWAYS_INLINE int GetCoreID() { return trax_getid(2); }
TRAX_ALWAYS_INLINE int GetL2ID() { return trax_getid(3); }

// Legacy simtrax work-arounds, no longer needed.
#define usei(x)
#define usef(x)

#ifndef TRAX_NO_MODERN_API
#include "trax/geometry.hpp"
#endif

#endif // __cplusplus

#endif // TRAX_HPP
