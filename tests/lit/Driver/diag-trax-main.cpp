// A program must define trax_main; a program written with main() is pointed at it.
// RUN: not trax-cc -emit-llvm %s -o %t.bc 2>&1 | FileCheck %s
// RUN: not trax-cc -emit-llvm -DNO_MAIN %s -o %t.bc 2>&1 | FileCheck %s --check-prefix=NONE
// -c compiles a part of a program: no trax_main needed.
// RUN: trax-cc -c %s -o %t.o
// REQUIRES: trax-cc
#include "trax.hpp"

#ifndef NO_MAIN
int main() {
  // CHECK: diag-trax-main.cpp:[[@LINE-1]]:5: error: no 'trax_main' function: every TRaX thread starts at 'void trax_main()'
  // CHECK-NEXT: {{^}}   {{[0-9]+}} | int main() {
  // CHECK-NEXT: {{^}}      |     ^~~~
  // CHECK-NEXT: {{^}}      |     trax_main
  return 0;
}
#endif
// NONE: error: no 'trax_main' function: every TRaX thread starts at 'void trax_main()'
