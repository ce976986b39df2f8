// --max-instructions stops a runaway thread with its place in the source.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O1 %s -o %t.elf
// RUN: not trax-sim --tms 1 --tps 1 -q --max-instructions 5000 %t.elf 2>&1 | FileCheck %s
#include <trax.hpp>

__attribute__((noinline)) void spin() {
  for (;;)
    atomicinc(1);
}

void trax_main() { spin(); }

// CHECK: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `{{.*}}`: {{.*}}instruction limit{{.*}}; the thread executed 5000 instructions
// The limit lands on the loop's ginc (inlined atomicinc, line 9) or on its back-edge jump
// (the for, line 8), depending on how many instructions the start-up code takes.
// CHECK-NEXT: {{at .*inlined into spin at .*instruction-limit.cpp:9:|at spin at .*instruction-limit.cpp:8:}}
