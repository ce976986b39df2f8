// The cycle-level model's barrier deadlock: the report says which threads wait where
// (file:line) and which have halted, as the functional model's does (Fault/deadlock.cpp).
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O1 %s -o %t.elf
// RUN: not trax-sim --timing --tms 2 --tps 3 -q --host-threads 2 %t.elf 2>&1 | FileCheck %s
#include <trax.hpp>

void trax_main() {
  if (atomicinc(0) == 0)
    return; // the first thread to ask halts instead of waiting
  barrier(1);
  printf("never\n");
}

// CHECK: trax-sim: fault in thread {{[0-9]+}} {{.*}}: deadlock{{.*}}; 5 threads wait at a barrier, 0 wait for a semaphore, 1 have halted (a barrier needs every thread)
// CHECK: 5 threads wait at a barrier at pc 0x{{[0-9a-f]+}} in {{.*}}deadlock.cpp:11:{{.*}}: threads 1-5
// CHECK: 1 thread has halted at pc 0x{{[0-9a-f]+}}{{.*}}: thread 0
// CHECK-NOT: never
