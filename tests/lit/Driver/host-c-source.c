// A C source stays C in the --host build too (it was compiled as C++, and its trax_main got a
// C++ name the host runtime could not find), and prints what the TRaX build prints.
// RUN: trax-cc -O2 %s -o %t.trax
// RUN: trax-sim %t.trax --tms 1 --tps 1 -q > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 1 --tps 1 > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// RUN: not trax-cc -fsyntax-only -DWITH_TRAX_HPP %s 2>&1 | FileCheck %s --check-prefix=CXX
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#ifdef WITH_TRAX_HPP
#include "trax.hpp"
// CXX: error: "trax.hpp is C++: compile this file as C++ (.cpp), or use only the C headers (stdio.h, math.h, ...) from C"
// CXX-NOT: error:
#endif
#include <math.h>
#include <stdio.h>
#include <string.h>

void trax_main(void) {
  char word[16];
  strcpy(word, "c-source");
  printf("%s %d %d\n", word, (int)strlen(word), (int)(sqrtf(81.0f)));
  // CHECK: c-source 8 9
}
