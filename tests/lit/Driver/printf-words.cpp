// printf keeps floats as binary32 words: no double, no varargs, one print operation.
// RUN: trax-cc -S -emit-llvm -O2 %s -o - | FileCheck %s
// REQUIRES: trax-cc
#include "trax.hpp"

// CHECK-LABEL: define {{.*}} @trax_main(
void trax_main() {
  // CHECK: store i32 42,
  // CHECK: store i32 1075838976,
  // CHECK: store i32 ptrtoint (ptr @{{.*}} to i32),
  // CHECK: call void @__trax_print(ptr {{.*}}@{{.*}}, ptr {{.*}})
  printf("answer %d, %f, %s\n", 42, 2.5f, "ok");
}
// CHECK-NOT: double
