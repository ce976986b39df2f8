// The diagnostic handler that locates inline-asm errors (docs/backend.md "Inline
// assembly") serves the backend's other errors too: a call to a function declared with
// __attribute__((error)) is located through the same !srcloc table, an unsupported
// operation through its debug location (-g) or else by its function; trax-cc exits 1.
// RUN: not trax-cc -g -O2 %s -o %t.trax 2> %t.g.txt
// RUN: FileCheck %s --check-prefixes=CHECK,DEBUG < %t.g.txt
// RUN: not trax-cc -O0 %s -o %t.trax 2> %t.O0.txt
// RUN: FileCheck %s --check-prefixes=CHECK,NODEBUG < %t.O0.txt
// RUN: trax-cc -O0 %s -o %t.trax 2>/dev/null || test $? -eq 1
// REQUIRES: trax-cc, trax-backend
#include "trax.hpp"

extern "C" void __trax_frobnicate();
void forbidden() __attribute__((error("not on TRaX")));

void trax_main() {
  if (GetThreadID() == 99)
    forbidden();
  // CHECK-DAG: inline-asm-other-errors.cpp:[[@LINE-1]]:5: error: call to 'forbidden()' declared with 'error' attribute: not on TRaX
  __trax_frobnicate();
  // DEBUG-DAG: inline-asm-other-errors.cpp:[[@LINE-1]]:3: error: in function 'trax_main': '__trax_frobnicate' is reserved for TRaX operations
  // NODEBUG-DAG: trax-cc: error: in function 'trax_main': '__trax_frobnicate' is reserved for TRaX operations
}
// CHECK: trax-cc: error: code generation failed (2 errors)
