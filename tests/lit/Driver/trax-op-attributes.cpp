// Every reserved __trax_* operation reaches the backend with exactly the attributes of
// docs/backend.md, so the optimiser may CSE and hoist the pure ones and keeps the others
// where they are; the effects are the operation's whatever a declaration in the source says
// (a user's `__attribute__((const))` on __trax_gincreset would otherwise merge two calls).
// REQUIRES: trax-cc
// RUN: split-file %s %t
// RUN: trax-cc -S -emit-llvm -O0 %t/ops.cpp -o - | FileCheck %s
// RUN: trax-cc -S -emit-llvm -O2 %t/userdecl.cpp -o - | FileCheck %s --check-prefix=USER

// CHECK-DAG: declare {{.*}} i32 @__trax_threadid() #[[PURE:[0-9]+]]
// CHECK-DAG: declare {{.*}} i32 @__trax_coreid() #[[PURE]]
// CHECK-DAG: declare {{.*}} i32 @__trax_l2id() #[[PURE]]
// CHECK-DAG: declare {{.*}} float @__trax_rsqrt(float noundef) #[[PURE]]
// CHECK-DAG: declare {{.*}} float @__trax_rcp(float noundef) #[[PURE]]
// CHECK-DAG: declare {{.*}} float @__trax_rand() #[[PRIVATE:[0-9]+]]
// CHECK-DAG: declare {{.*}} i32 @__trax_clock() #[[PRIVATE]]
// CHECK-DAG: declare {{.*}} void @__trax_printi(i32 noundef) #[[PRIVATE]]
// CHECK-DAG: declare {{.*}} void @__trax_printf(float noundef) #[[PRIVATE]]
// CHECK-DAG: declare {{.*}} void @__trax_print(ptr noundef, ptr noundef) #[[PRINT:[0-9]+]]
// CHECK-DAG: declare {{.*}} void @__trax_barrier() #[[SYNC:[0-9]+]]
// CHECK-DAG: declare {{.*}} void @__trax_semacq(i32 noundef) #[[SYNC]]
// CHECK-DAG: declare {{.*}} void @__trax_semrel(i32 noundef) #[[SYNC]]
// CHECK-DAG: declare {{.*}} i32 @__trax_gincreset(i32 noundef, i32 noundef) #[[SYNC]]
// CHECK-DAG: declare {{.*}} void @__trax_halt() #[[HALT:[0-9]+]]
// The enum attributes come first; the next one is a string attribute ("...").
// CHECK-DAG: attributes #[[PURE]] = { nosync nounwind willreturn memory(none) "
// CHECK-DAG: attributes #[[PRIVATE]] = { nosync nounwind willreturn memory(inaccessiblemem: readwrite) "
// CHECK-DAG: attributes #[[PRINT]] = { nosync nounwind willreturn memory(read, inaccessiblemem: readwrite) "
// CHECK-DAG: attributes #[[SYNC]] = { nounwind "
// CHECK-DAG: attributes #[[HALT]] = { noreturn nounwind memory(inaccessiblemem: readwrite) "

// USER-LABEL: define {{.*}}trax_main{{.*}}(
// USER: call i32 @__trax_gincreset(i32 noundef 0, i32 noundef 10)
// USER: call i32 @__trax_gincreset(i32 noundef 0, i32 noundef 10)
// USER: declare {{.*}} i32 @__trax_gincreset(i32 noundef, i32 noundef) {{.*}}#[[G:[0-9]+]]
// USER: attributes #[[G]] = { nounwind "

//--- ops.cpp
#include "trax.hpp"
void trax_main() {
  int t = __trax_threadid() + __trax_coreid() + __trax_l2id();
  float f = __trax_rsqrt(2.0f) + __trax_rcp(3.0f) + __trax_rand();
  unsigned c = __trax_clock();
  __trax_printi(t + (int)c);
  __trax_printf(f);
  unsigned words[1] = {1};
  __trax_print("%d\n", words);
  __trax_barrier();
  __trax_semacq(1);
  __trax_semrel(1);
  __trax_printi(__trax_gincreset(0, 10));
  __trax_halt();
}
//--- userdecl.cpp
extern "C" int __trax_gincreset(int, int) __attribute__((const));
extern "C" void __trax_printi(int);
void trax_main() {
  __trax_printi(__trax_gincreset(0, 10));
  __trax_printi(__trax_gincreset(0, 10));
}
