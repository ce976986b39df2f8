// TRaX has no heap: new, delete and the C allocation functions are errors; placement new
// into existing storage is fine.
// RUN: not trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// REQUIRES: trax-cc
#include "trax.hpp"

extern "C" void *malloc(__SIZE_TYPE__);
extern "C" void free(void *);
inline void *operator new(__SIZE_TYPE__, void *where) noexcept { return where; }

struct Node {
  int value;
};

void trax_main() {
  Node *n = new Node{1};
  // CHECK: diag-heap.cpp:[[@LINE-1]]:13: error: heap allocation with 'new': TRaX has no heap; use local variables, or global memory (loadi/storei, trax::global<T>)
  delete n;
  // CHECK: diag-heap.cpp:[[@LINE-1]]:3: error: 'delete': TRaX has no heap
  void *p = malloc(16);
  // CHECK: diag-heap.cpp:[[@LINE-1]]:13: error: call to 'malloc': TRaX has no heap
  free(p);
  // CHECK: diag-heap.cpp:[[@LINE-1]]:3: error: call to 'free': TRaX has no heap
  alignas(Node) unsigned char storage[sizeof(Node)];
  Node *placed = new (storage) Node{2};
  // CHECK-NOT: diag-heap.cpp:[[@LINE-1]]
  (void)placed;
}
// CHECK: 4 errors generated.
