// Several translation units: -c makes bitcode objects, and the link optimises them with the
// runtime as one program (the other file's function is inlined, the runtime's sin with it).
// RUN: trax-cc -c %s -o %t.main.o
// RUN: trax-cc -c %S/Inputs/shading.cpp -o %t.shading.o
// RUN: trax-cc -emit-llvm %t.main.o %t.shading.o -o - | FileCheck %s
// The same straight from the sources.
// RUN: trax-cc -emit-llvm %s %S/Inputs/shading.cpp -o - | FileCheck %s
// A program without trax_main: the link says so.
// RUN: not trax-cc -emit-llvm %S/Inputs/shading.cpp -o - 2>&1 | FileCheck %s --check-prefix=NOMAIN
// REQUIRES: trax-cc
#include "trax.hpp"

float brightness(int pixel);

void trax_main() {
  int fb = GetFrameBuffer();
  for (int pixel = atomicinc(0); pixel < GetXRes() * GetYRes(); pixel = atomicinc(0))
    storef(brightness(pixel), fb, 3 * pixel);
}
// CHECK: @__trax_slots = internal constant i64 146
// CHECK: define {{.*}}void @_start()
// CHECK-NOT: call {{.*}}brightness
// CHECK-NOT: call {{.*}}@_ZN4trax3sinEf
// CHECK: call void @__trax_halt()
// NOMAIN: no 'trax_main' function: every TRaX thread starts at 'void trax_main()'
