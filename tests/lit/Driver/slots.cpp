// The linked program records the header slots it reads in .trax.slots (bit k = slot k).
// XRES (1), INV_XRES (2), YRES (4) and START_FB (7): 2 + 4 + 16 + 128 = 150.
// RUN: trax-cc -emit-llvm %s -o - | FileCheck %s
// At -O0 too (the mask comes from an optimised copy; the code itself stays unoptimised).
// RUN: trax-cc -O0 -emit-llvm %s -o - | FileCheck %s
// A loop over every header slot makes the mask all ones.
// RUN: trax-cc -emit-llvm -DWALK %s -o - | FileCheck %s --check-prefix=WALK
// REQUIRES: trax-cc
#include "trax.hpp"

void trax_main() {
  int fb = GetFrameBuffer();
  int w = GetXRes(), h = GetYRes();
  for (int pix = atomicinc(0); pix < w * h; pix = atomicinc(0))
    storef((pix % w) * GetInvXRes(), fb, 3 * pix);
#ifdef WALK
  for (int slot = 1; slot < 64; ++slot)
    trax_printi(loadi(0, slot));
#endif
}
// CHECK: @__trax_slots = internal constant i64 150, section ".trax.slots", align 8
// WALK: @__trax_slots = internal constant i64 -1, section ".trax.slots", align 8
// The runtime comes in; only what is used stays.
// CHECK: define {{.*}} @_start()
// CHECK-NOT: define {{.*}} @_ZN4trax3sinEf
