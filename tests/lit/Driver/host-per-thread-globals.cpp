// Every TRaX thread has its own copy of the globals and runs the global constructors and
// destructors; the --host build gives each host thread its own copy too (thread_local, the
// constructors run at the start of each TRaX thread), so a program that keeps per-thread state
// in a global prints the same on both. A shared copy would print the last writer's id four
// times after the barrier.
// RUN: trax-cc -O2 -Wno-trax-mutable-global %s -o %t.trax
// RUN: trax-sim %t.trax --tms 1 --tps 4 -q > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host -Wno-trax-mutable-global %s -o %t.host
// RUN: %t.host --tms 1 --tps 4 > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"

struct Counter {
  int made;
  Counter() : made(100) {}
  ~Counter() { printf("thread %d destroys its counter at %d\n", GetThreadID(), made); }
};

Counter counter;
int mine = -1;
int *alias = &mine; // holds the address of this thread's own copy, on --host too

void trax_main() {
  *alias = GetThreadID();
  counter.made += GetThreadID();
  barrier(1);
  printf("thread %d sees %d\n", GetThreadID(), mine);
}

// CHECK-DAG: thread 0 sees 0
// CHECK-DAG: thread 1 sees 1
// CHECK-DAG: thread 2 sees 2
// CHECK-DAG: thread 3 sees 3
// CHECK-DAG: thread 3 destroys its counter at 103
