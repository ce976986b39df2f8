// Mutable globals are per-thread copies on TRaX: a warning pointing to global memory.
// RUN: trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// RUN: not trax-cc -fsyntax-only -Werror %s 2>&1 | FileCheck %s --check-prefix=WERROR
// RUN: trax-cc -fsyntax-only -Wno-trax-mutable-global %s 2>&1 | count 0
// REQUIRES: trax-cc
#include "trax.hpp"

int hits = 0;
// CHECK: diag-mutable-global.cpp:[[@LINE-1]]:5: warning: mutable global variable 'hits': each TRaX thread has its own copy in its local store, so writes are not shared between threads; make it const, or keep shared data in global memory (loadi/storei, trax::global<T>)
// WERROR: diag-mutable-global.cpp:[[@LINE-2]]:5: error: mutable global variable 'hits'
const int limit = 10;
constexpr float scale = 2.0f;
// CHECK-NOT: 'limit'
// CHECK-NOT: 'scale'

void trax_main() {
  static int calls;
  // CHECK: diag-mutable-global.cpp:[[@LINE-1]]:14: warning: mutable static variable 'calls'
  ++calls;
  hits += limit;
}
// CHECK: 2 warnings generated.
