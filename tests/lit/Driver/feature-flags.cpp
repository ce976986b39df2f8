// -fapprox-special selects the approximate special functions and -mfma the fused
// multiply-add; by default both stay off (correctly rounded, separately rounded).
// RUN: trax-cc -S %s -o - | FileCheck %s --check-prefix=DEFAULT
// RUN: trax-cc -S -fapprox-special -mfma %s -o - | FileCheck %s --check-prefix=FEATURES
// REQUIRES: trax-cc, trax-backend
#include "trax.hpp"

void trax_main() {
  float x = loadf(0, 100);
  storef(1.0f / x, 0, 101);
  // DEFAULT: frcp
  // FEATURES: frcpa
  storef(2.0f / x, 0, 102);
  // DEFAULT: fdiv
  // FEATURES: fdiva
  storef(invsqrt(x), 0, 103);
  // DEFAULT: frsqrt
  // FEATURES: frsqrta
  storef(x * 3.0f + 1.0f, 0, 104);
  // DEFAULT: fmul
  // DEFAULT: fadd
  // FEATURES: fmadd
}
