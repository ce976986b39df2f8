// A global-memory fault names the word address, the memory's size and the source line.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O1 %s -o %t.elf
// The loads from computed addresses make trax-cc mark every scene slot as read: give a scene.
// RUN: not trax-sim --tms 1 --tps 1 -q --mem-size 1048576 --model %trax_src/samples/cornell/cornell.obj \
// RUN:   --view-file %trax_src/samples/cornell/cornell.view \
// RUN:   --light-file %trax_src/samples/cornell/cornell.light %t.elf 2>&1 | FileCheck %s
#include <trax.hpp>

__attribute__((noinline)) float readGlobal(int address) { return loadf(address, 0); }

void trax_main() { printf("%f\n", readGlobal(atomicinc(0) + 0x200000)); }

// CHECK: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `{{.*}}`: global memory access out of range at word address 0x{{[0-9a-f]+}} (global memory has 1048576 words)
// CHECK-NEXT: at loadf at {{.*}}intrinsics.hpp:{{[0-9]+}}:{{[0-9]+}}, inlined into readGlobal at {{.*}}global-fault.cpp:10:
