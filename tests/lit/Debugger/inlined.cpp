// Optimised code (-O2): a breakpoint on a line of an inlined function stops in the inlined
// copy; bt shows the inlined frame and the function it was inlined into; variables without
// a location print as <optimized out>; next steps over the inlined call.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O2 %s -o %t.elf
// RUN: sed -n 's|^// DBG: ||p' %s > %t.dbg
// RUN: trax-sim --tms 1 --tps 1 -q %t.elf --debug-script %t.dbg | FileCheck %s
#include <trax.hpp>

static inline float shade(float x) {
  float s = sqrt(x) * 0.5f;
  return s;
}

__attribute__((noinline)) float sumShades(int n) {
  float total = 0;
  for (int k = 0; k < n; ++k)
    total += shade(float(k + 1));
  return total;
}

void trax_main() {
  int id = atomicinc(0);
  float r = sumShades(id + 4);
  storef(r, 0, 60 + id);
}

// DBG: break inlined.cpp:11
// CHECK: Breakpoint 1 at 0x{{[0-9a-f]+}}: {{.*}}inlined.cpp:11
// DBG: run
// CHECK: Thread 0 hit Breakpoint 1, shade (x=<optimized out>) at {{.*}}inlined.cpp:11
// DBG: bt
// CHECK: #0  shade (x=<optimized out>) at {{.*}}inlined.cpp:11
// CHECK-NEXT: #1  sumShades (n=4) at {{.*}}inlined.cpp:18
// CHECK-NEXT: #2  0x{{[0-9a-f]+}} in trax_main () at {{.*}}inlined.cpp:24
// DBG: info locals
// CHECK: s = <optimized out>
// DBG: up
// CHECK: #1  sumShades (n=4) at {{.*}}inlined.cpp:18
// DBG: p total
// CHECK: total = 0
// DBG: p n
// CHECK: n = 4
// DBG: delete
// DBG: next
// CHECK: (trax-db) next
// CHECK-NEXT: sumShades (n=4) at {{.*}}inlined.cpp:18
// DBG: next
// CHECK: (trax-db) next
// CHECK-NEXT: 17{{.*}}for (int k = 0; k < n; ++k)
// DBG: quit
