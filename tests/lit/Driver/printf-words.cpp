// printf keeps floats as binary32 words: no double, no varargs, one print operation.
// RUN: trax-cc -S -emit-llvm -O2 %s -o - | FileCheck %s
// A double or a 64-bit integer does not compile, pointing at the call.
// RUN: not trax-cc -fsyntax-only -DBAD %s 2>&1 | FileCheck %s --check-prefix=BAD
// REQUIRES: trax-cc
#include "trax.hpp"

// CHECK-LABEL: define {{.*}} @trax_main(
void trax_main() {
  // CHECK: store i32 42,
  // CHECK: store i32 1075838976,
  // CHECK: store i32 ptrtoint (ptr @{{.*}} to i32),
  // CHECK: call void @__trax_print(ptr {{.*}}@{{.*}}, ptr {{.*}})
  printf("answer %d, %f, %s\n", 42, 2.5f, "ok");
#ifdef BAD
  long long big = 1;
  printf("%d\n", big);
  // BAD: error: static assertion failed {{.*}}printf: a 64-bit integer does not fit a print word
  // BAD: printf-words.cpp:[[@LINE-2]]:3: note: in instantiation of function template specialization
  printf("%f\n", 0.5);
  // BAD: printf-words.cpp:[[@LINE-1]]:18: error: double-precision literal
#endif
}
// CHECK-NOT: double
