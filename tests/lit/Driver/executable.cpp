// The linked executable: .text, the local-store data, the .trax.slots mask (XRES, YRES,
// START_FB: bits 1, 4, 7 = 0x92) and, with -g, DWARF.
// RUN: trax-cc -O2 -g %s -o %t.trax
// RUN: trax-objdump -h %t.trax | FileCheck %s
// RUN: readelf -x .trax.slots %t.trax | FileCheck %s --check-prefix=MASK
// RUN: trax-cc -O2 %s -o %t.nodebug.trax
// RUN: trax-objdump -h %t.nodebug.trax | FileCheck %s --check-prefix=NODEBUG
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-objdump
#include "trax.hpp"

void trax_main() {
  int fb = GetFrameBuffer();
  for (int pixel = atomicinc(0); pixel < GetXRes() * GetYRes(); pixel = atomicinc(0))
    storef(0.5f, fb, 3 * pixel);
}
// CHECK: .text
// CHECK: .trax.slots 00000008
// CHECK: .debug_info
// CHECK: .debug_line
// NODEBUG-NOT: .debug
// MASK: 92000000 00000000
