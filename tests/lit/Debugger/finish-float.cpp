// finish reads a float result from t0 and an int result from a0 (docs/isa.md calling
// convention: f32 arguments in t0..t7, i32 in a0..a7); info args shows both classes.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O0 %s -o %t.elf
// RUN: sed -n 's|^// DBG: ||p' %s > %t.dbg
// RUN: trax-sim --tms 1 --tps 1 -q %t.elf --debug-script %t.dbg | FileCheck %s
#include <trax.hpp>

__attribute__((noinline)) float scaled(int n, float x) { return x * 0.5f + n; }
__attribute__((noinline)) int rounded(float x, int bias) { return int(x) + bias; }

void trax_main() {
  float r = scaled(2, 3.0f);
  trax_printi(rounded(r, 10));
}

// DBG: break scaled
// DBG: break rounded
// DBG: run
// CHECK: hit Breakpoint 1, scaled (n=2, x=3) at {{.*}}finish-float.cpp:9
// DBG: info args
// CHECK: n = 2
// CHECK-NEXT: x = 3
// DBG: finish
// CHECK: Run till exit from #0  scaled (n=2, x=3)
// CHECK: Value returned is $t0 = 3.5 (0x40600000)
// DBG: continue
// CHECK: hit Breakpoint 2, rounded (x=3.5, bias=10) at {{.*}}finish-float.cpp:10
// DBG: finish
// CHECK: Value returned is $a0 = 13 (0x0000000d)
// DBG: continue
