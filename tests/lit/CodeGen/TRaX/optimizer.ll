; The optimiser sees through the TRaX operations: a pure one is hoisted out of a loop,
; a repeated global-memory load is CSE'd, and global stores do not move across a
; barrier. IR level (opt-19, which needs no target: the attributes and the address
; space carry the meaning) and after code generation (llc with MachineLICM and the DAG).
; The address spaces being disjoint is TRaX knowledge (TRaXAliasAnalysis), which the
; optimiser gets from the TRaX TargetMachine: trax-llc -opt-ir runs -O2 with it.
; REQUIRES: trax-backend, trax-llc
; RUN: opt -S -passes='loop-mssa(licm),early-cse<memssa>' < %s | FileCheck %s --check-prefix=IR
; RUN: trax-llc -O2 -opt-ir -emit-ir %s -o - | FileCheck %s --check-prefix=TRAXAA
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

declare i32 @__trax_threadid() nounwind willreturn memory(none)
declare void @__trax_barrier() nounwind
declare void @__trax_printi(i32) nounwind willreturn memory(inaccessiblemem: readwrite)

; IR-LABEL: @hoist(
; IR: entry:
; IR-NEXT: %t = call i32 @__trax_threadid()
; IR: loop:
; IR-NOT: @__trax_threadid
; IR: exit:
; CHECK-LABEL: hoist:
; CHECK: threadid
; CHECK: .LBB0_1:
; CHECK-NOT: threadid
; CHECK: bne
define void @hoist(i32 %n) {
entry:
  br label %loop
loop:
  %i = phi i32 [ 0, %entry ], [ %i1, %loop ]
  %t = call i32 @__trax_threadid()
  %v = add i32 %t, %i
  call void @__trax_printi(i32 %v)
  %i1 = add i32 %i, 1
  %c = icmp ne i32 %i1, %n
  br i1 %c, label %loop, label %exit
exit:
  ret void
}

; IR-LABEL: @cse_global_load(
; IR: load i32, ptr addrspace(1)
; IR-NOT: load
; IR: ret
; CHECK-LABEL: cse_global_load:
; CHECK: ldg
; CHECK-NOT: ldg
; CHECK: jalr zero, ra, 0
define i32 @cse_global_load(ptr addrspace(1) %p) {
  %a = load i32, ptr addrspace(1) %p
  %b = load i32, ptr addrspace(1) %p
  %r = add i32 %a, %b
  ret i32 %r
}

; A local store does not alias global memory, so the global load still folds across it.
; TRAXAA-LABEL: @no_alias_local(
; TRAXAA: load i32, ptr addrspace(1)
; TRAXAA-NOT: load
; TRAXAA: ret
define i32 @no_alias_local(ptr addrspace(1) %p, ptr %q) {
  %a = load i32, ptr addrspace(1) %p
  store i32 1, ptr %q
  %b = load i32, ptr addrspace(1) %p
  %r = add i32 %a, %b
  ret i32 %r
}

; IR-LABEL: @barrier_orders(
; IR: store i32 1
; IR-NEXT: call void @__trax_barrier()
; IR-NEXT: store i32 2
; IR: load i32
; CHECK-LABEL: barrier_orders:
; CHECK: stg
; CHECK-NOT: {{stg|ldg}}
; CHECK: barrier
; CHECK-NOT: ldg
; CHECK: stg
; CHECK: ldg
define i32 @barrier_orders(ptr addrspace(1) %p, ptr addrspace(1) %q) {
  store i32 1, ptr addrspace(1) %p
  call void @__trax_barrier()
  store i32 2, ptr addrspace(1) %q
  %v = load i32, ptr addrspace(1) %p
  ret i32 %v
}
