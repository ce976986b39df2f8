// --max-cycles stops a cycle-level run that has not finished, with every thread's place in
// the source, and exit status 1.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O1 %s -o %t.elf
// RUN: not trax-sim --max-cycles 2000 --tms 2 --tps 2 -q %t.elf 2>&1 | FileCheck %s
// RUN: trax-sim --max-cycles 2000 --tms 2 --tps 2 -q %t.elf; test $? = 1
#include <trax.hpp>

__attribute__((noinline)) void spin() {
  for (;;)
    atomicinc(1);
}

void trax_main() {
  if (atomicinc(0) == 0)
    return; // thread 0 (the first to ask) halts, the others spin for ever
  spin();
}

// CHECK: trax-sim: fault in thread {{[0-9]+}} {{.*}}: cycle limit reached (--max-cycles){{.*}}; the run reached cycle 2000: 3 threads still run, 0 wait at a barrier, 0 wait for a semaphore, 1 have halted
// CHECK-DAG: {{[0-9]}} thread{{s?}} {{is|are}} runnable at pc 0x{{[0-9a-f]+}} in {{.*}}max-cycles.cpp:{{10|11}}:{{.*}}: thread{{s?}} {{[1-3]}}
// CHECK-DAG: 1 thread has halted at pc 0x{{[0-9a-f]+}}{{.*}}: thread 0
