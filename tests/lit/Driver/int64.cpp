// 64-bit integers: the backend calls the runtime for variable shifts and division; trax-sim
// and --host agree, and a 64-bit division by zero stops the run with a fault report.
// RUN: trax-cc -O2 %s -o %t.trax
// RUN: trax-sim %t.trax --tms 1 --tps 1 -q > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 1 --tps 1 > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// RUN: not trax-sim %t.trax --tms 1 --tps 1 -q --width 4 2>&1 | FileCheck %s --check-prefix=ZERO
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"

void trax_main() {
  // Values the compiler cannot fold: XRES = 128, YRES = 128, NUM_SAMPLES = 1.
  long long a = loadi(0, TRAX_XRES) * 1000000000LL + 7, b = loadi(0, TRAX_YRES) - 11;
  unsigned long long c = static_cast<unsigned long long>(a) << (b & 63);
  long long n = -a;
  printf("%d %d %d %d %u %d\n", static_cast<int>(a / b), static_cast<int>(a % b),
         static_cast<int>(n / b), static_cast<int>(n % b), static_cast<unsigned>(c >> 40),
         static_cast<int>((a * b) >> 32));
  // CHECK: 1094017094 9 -1094017094 -9 57344 3486
  long long zero = loadi(0, TRAX_NUM_SAMPLES) - 1;
  if (GetXRes() == 4)
    printf("%d\n", static_cast<int>(a / zero));
  // ZERO: trax-sim: fault in thread 0 {{.*}}jump outside .text: target 0x00000000
}
