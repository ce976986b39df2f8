// Math functions the C library declares but the runtime does not have are an error at the
// user's line, never a link error.
// RUN: not trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// RUN: not trax-cc -O2 %s -o %t 2>&1 | FileCheck %s
// REQUIRES: trax-cc
#include <math.h>

float bessel(float x) {
  return j0f(x) + ynf(2, x);
  // CHECK: unavailable-math.cpp:[[@LINE-1]]:10: error: 'j0f' is unavailable: not in the TRaX runtime
  // CHECK: unavailable-math.cpp:[[@LINE-2]]:19: error: 'ynf' is unavailable: not in the TRaX runtime
}

void trax_main() {}
