// printf("%s") of a local buffer filled just before: the print reads the buffer through a word
// of its argument array, so the optimiser must keep the stores (at -O2 they were dropped and
// "[]" was printed).
// RUN: trax-cc -O2 %s -o %t.o2
// RUN: trax-sim %t.o2 --tms 1 --tps 1 -q | FileCheck %s
// RUN: trax-cc -O0 %s -o %t.o0
// RUN: trax-sim %t.o0 --tms 1 --tps 1 -q | FileCheck %s
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"

void trax_main() {
  char b[8];
  for (int i = 0; i < 7; ++i)
    b[i] = static_cast<char>('a' + i + loadi(0, TRAX_XRES) - loadi(0, TRAX_XRES));
  b[7] = 0;
  printf("[%s]\n", b);
  // CHECK: [abcdefg]
}
