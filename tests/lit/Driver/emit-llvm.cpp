// -S -emit-llvm gives TRaX IR: the triple and riscv32's datalayout, no RISC-V attributes,
// global memory in address space 1 (4 x word address), global registers as atomics in
// address space 2, and the __trax_* operations with their memory effects.
// RUN: trax-cc -S -emit-llvm -O2 %s -o - | FileCheck %s
// REQUIRES: trax-cc
#include "trax.hpp"

// CHECK: target datalayout = "e-m:e-p:32:32-i64:64-n32-S128"
// CHECK: target triple = "trax-unknown-elf"

// CHECK-LABEL: define {{.*}} @_Z5shadei(
int shade(int pixel) {
  // CHECK: load i32, ptr addrspace(1) inttoptr (i32 28 to ptr addrspace(1))
  int fb = GetFrameBuffer();
  // CHECK: [[ADDR:%.*]] = shl i32 {{%.*}}, 2
  // CHECK: [[PTR:%.*]] = inttoptr i32 [[ADDR]] to ptr addrspace(1)
  // CHECK: store float 5.000000e-01, ptr addrspace(1) [[PTR]]
  storef(0.5f, fb, 3 * pixel);
  // CHECK: atomicrmw add ptr addrspace(2) inttoptr (i32 4 to ptr addrspace(2)), i32 1 seq_cst
  return atomicinc(1);
}

// CHECK-LABEL: define {{.*}} @trax_main(
void trax_main() {
  // CHECK: call i32 @__trax_threadid()
  // CHECK: call void @__trax_printi(
  trax_printi(GetThreadID());
  // CHECK: call void @__trax_barrier()
  trax_barrier();
}

// CHECK-DAG: declare {{.*}} i32 @__trax_threadid() {{.*}}#[[PURE:[0-9]+]]
// CHECK-DAG: declare {{.*}} void @__trax_printi(i32 noundef) {{.*}}#[[PRIVATE:[0-9]+]]
// CHECK-DAG: attributes #[[PURE]] = { {{.*}}memory(none)
// CHECK-DAG: attributes #[[PRIVATE]] = { {{.*}}memory(inaccessiblemem: readwrite)
// CHECK-NOT: target-cpu
// CHECK-NOT: target-features
// CHECK-NOT: target-abi
