// A failed assert prints file:line, the function and the expression, then stops the thread with
// a fault that trax-sim locates (exit status 1), at -O0 and -O2; NDEBUG removes it.
// RUN: trax-cc -O0 -g %s -o %t.o0
// RUN: not trax-sim %t.o0 --tms 1 --tps 1 -q > %t.o0.out 2> %t.o0.err
// RUN: FileCheck %s --check-prefix=MESSAGE < %t.o0.out
// RUN: FileCheck %s --check-prefix=FAULT < %t.o0.err
// RUN: trax-cc -O2 -g %s -o %t.o2
// RUN: not trax-sim %t.o2 --tms 1 --tps 1 -q > %t.o2.out 2> %t.o2.err
// RUN: FileCheck %s --check-prefix=MESSAGE < %t.o2.out
// RUN: FileCheck %s --check-prefix=FAULT < %t.o2.err
// RUN: trax-cc -O2 -DNDEBUG %s -o %t.ndebug
// RUN: trax-sim %t.ndebug --tms 1 --tps 1 -q | FileCheck %s --check-prefix=NDEBUG
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include <cassert>

#include "trax.hpp"

void trax_main() {
  int pixels = GetXRes();
  assert(pixels == 12345);
  // MESSAGE: assert.cpp:[[@LINE-1]]: void trax_main(): Assertion `pixels == 12345' failed.
  // FAULT: trax-sim: fault in thread 0
  // FAULT: at trax_main at {{.*}}assert.cpp:[[@LINE-3]]
  printf("after %d\n", pixels > 0);
  // NDEBUG: after 1
}
