// The float functions that used to fail at link time (docs/runtime.md "Math"): fmaf and
// std::fma without -mfma (the runtime's exact fmaf) and with it (the fmadd instruction), the
// error and gamma functions, strtof, remquof, scalblnf and nanf. Each runs on trax-sim and with
// --host, and both print the same bits. atof returns double: the TRaX double error, at the
// user's line.
// RUN: trax-cc -O2 %s -o %t.sim
// RUN: trax-sim %t.sim --tms 1 --tps 1 -q > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc -O0 %s -o %t.o0
// RUN: trax-sim %t.o0 --tms 1 --tps 1 -q | diff %t.sim.txt -
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 1 --tps 1 > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// With -mfma, std::fma is the instruction, and gives the same bits.
// RUN: trax-cc -O2 -mfma %s -o %t.fma
// RUN: trax-objdump -d %t.fma | FileCheck %s --check-prefix=FMA
// RUN: trax-sim %t.fma --fma --tms 1 --tps 1 -q | diff %t.sim.txt -
// RUN: trax-cc -O2 %s -o %t.nofma
// RUN: trax-objdump -d %t.nofma | FileCheck %s --check-prefix=NOFMA
// RUN: not trax-cc -fsyntax-only -DUSE_ATOF %s 2>&1 | FileCheck %s --check-prefix=ATOF
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim, trax-objdump
// FMA: fmadd
// NOFMA-NOT: fmadd
#include <cmath>
#include <math.h>
#include <stdlib.h>
#include <trax.hpp>

#ifdef USE_ATOF
float parsed(const char *s) {
  return atof(s);
  // ATOF: math-extra.cpp:[[@LINE-1]]:10: error: call to 'atof' returns 'double'
}
#endif

namespace {
unsigned bitsOf(float x) { return __builtin_bit_cast(unsigned, x); }
// The bits, or "nan" (NaN bits differ between TRaX's canonical NaN and the host's).
void show(const char *name, float x) {
  if (x != x)
    printf("%s nan\n", name);
  else
    printf("%s %08x\n", name, bitsOf(x));
}
} // namespace

void trax_main() {
  volatile float one = 1.0f;
  float a = one + 0x1p-12f, tiny = one * 0x1p-80f;
  // The double-rounding case: a * a = 1 + 2^-11 + 2^-24 is a halfway point.
  show("fmaf", fmaf(a, a, tiny));
  // CHECK: fmaf 3f801001
  show("std::fma", std::fma(one * 3.0f, one / 3.0f, -one));
  // CHECK: std::fma 33000000
  show("fma-underflow", std::fma(one * 0x1p-100f, one * 0x1p-60f, one * 0x1p-149f));
  // CHECK: fma-underflow 00000001
  for (float x : {-3.5f, -0.3f, 0.0f, 0.4f, 1.0f, 2.5f, 9.0f}) {
    show("erff", erff(one * x));
    show("erfcf", std::erfc(one * x));
  }
  show("tgammaf(5)", tgammaf(one * 5.0f));
  // CHECK: tgammaf(5) 41c00000
  show("tgammaf(-2.5)", std::tgamma(one * -2.5f));
  show("tgammaf(30.5)", tgammaf(one * 30.5f));
  show("tgammaf(-3)", tgammaf(one * -3.0f));
  // CHECK: tgammaf(-3) nan
  show("lgammaf(2)", lgammaf(one * 2.0f));
  // CHECK: lgammaf(2) 00000000
  show("lgammaf(0.001)", std::lgamma(one * 0.001f));
  show("lgammaf(-7.5)", lgammaf(one * -7.5f));
  show("lgammaf(1e30)", lgammaf(one * 1e30f));
  const char *texts[] = {"3.14159265358979323846", "-1e-45", "0x1.8p-3",
                         "1.17549421e-38", "inf", "  +2.5e3xyz", "1e39", "nope"};
  for (const char *t : texts) {
    char *end = nullptr;
    float v = strtof(t, &end);
    show("strtof", v);
    printf("  consumed %d\n", static_cast<int>(end - t));
  }
  // CHECK: strtof 40490fdb
  // CHECK: strtof 80000001
  // CHECK: strtof 3e400000
  // CHECK: strtof 007fffff
  int q = 0;
  show("remquof", remquof(one * 10.0f, one * 3.0f, &q));
  printf("  quotient %d\n", q);
  // CHECK: remquof 3f800000
  // CHECK-NEXT: quotient 3
  show("scalblnf", scalblnf(one * 3.0f, -150L));
  // CHECK: scalblnf 00000002
  show("nanf", nanf(""));
  // CHECK: nanf nan
}
