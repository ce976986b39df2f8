// A barrier that not every thread reaches: the report says which threads wait where (file:line)
// and which have halted.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O1 %s -o %t.elf
// RUN: not trax-sim --tms 2 --tps 3 -q --host-threads 1 %t.elf 2>&1 | FileCheck %s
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
