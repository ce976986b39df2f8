// --host programs stop with a report and exit status 1 instead of crashing or hanging.
// RUN: trax-cc --host -DDEADLOCK %s -o %t.deadlock
// RUN: not %t.deadlock --tms 1 --tps 4 2>&1 | FileCheck %s --check-prefix=DEADLOCK
// DEADLOCK: trax-host: deadlock: 3 thread(s) wait on a semaphore, 0 at a barrier, and no other thread is running
// RUN: trax-cc --host -DOUT_OF_RANGE %s -o %t.range
// RUN: not %t.range --tms 1 --tps 2 --width 8 --height 8 --mem-size 100000 2>&1 | FileCheck %s --check-prefix=RANGE
// RANGE: trax-host: thread {{[01]}}: global memory access out of range: address 200000 (0x30d40)
// RUN: not %t.range --frobnicate 2>&1 | FileCheck %s --check-prefix=BADFLAG
// BADFLAG: The following argument was not expected: --frobnicate
// REQUIRES: trax-cc
#include "trax.hpp"

void trax_main() {
#ifdef DEADLOCK
  trax_semacq(0); // the first thread takes it and halts without releasing it
#endif
#ifdef OUT_OF_RANGE
  storei(1, 200000);
#endif
}
