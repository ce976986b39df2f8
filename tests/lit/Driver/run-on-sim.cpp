// End to end: trax-cc compiles and links a program, trax-sim runs it, and the --host build
// prints the same bytes.
// RUN: trax-cc -O2 %s -o %t.trax
// RUN: trax-sim %t.trax --tms 2 --tps 2 -q > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 2 --tps 2 > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"

namespace {
// Not inlined by hand: trax-cc inlines everything into trax_main.
float average(const float *values, int count) {
  float sum = 0.0f;
  for (int i = 0; i < count; ++i)
    sum += values[i];
  return sum / count;
}
} // namespace

void trax_main() {
  const float values[4] = {1.0f, 2.0f, 4.0f, 8.5f};
  int id = GetThreadID();
  int ticket = atomicinc(1);
  barrier(2);
  // Every thread synchronises at the same points, so trax-sim's rounds and the host's
  // flushes order the output the same way (thread-id order).
  int threads = global_reg_read(1);
  if (id == 0)
    printf("average %f, sqrt %.4f, sin %.5f, %d threads\n", average(values, 4), sqrt(2.0f),
           trax::sin(0.5f), threads);
  // CHECK: average 3.875000, sqrt 1.4142, sin 0.47943, 4 threads
  (void)ticket;
  trax_printi(id * 10);
  // CHECK-NEXT: 0
  // CHECK-NEXT: 10
  // CHECK-NEXT: 20
  // CHECK-NEXT: 30
}
