; Synchronising TRaX operations (barrier, semacq/semrel, gincreset) are memory clobbers to
; the optimiser, with the declarations trax-cc gives them (docs/backend.md): no global-memory
; load or store moves across them, none is forwarded or deleted across them. Each case has a
; control in which the operation is replaced by one that only touches inaccessible memory
; (printi): there the same optimisation happens, so the check would fail if the
; synchronising declarations lost their meaning.
; REQUIRES: trax-backend
; RUN: opt -S -passes='function(early-cse<memssa>,gvn,dse,loop-mssa(licm))' < %s | FileCheck %s --check-prefix=IR
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

declare void @__trax_barrier() nounwind
declare void @__trax_semacq(i32) nounwind
declare void @__trax_semrel(i32) nounwind
declare i32 @__trax_gincreset(i32, i32) nounwind
declare void @__trax_printi(i32) nounwind willreturn nosync memory(inaccessiblemem: readwrite)

; Two stores to the same word on both sides of a barrier both stay, in order.
; IR-LABEL: @store_barrier_store(
; IR-NEXT: store i32 1, ptr addrspace(1) %p
; IR-NEXT: call void @__trax_barrier()
; IR-NEXT: store i32 2, ptr addrspace(1) %p
; CHECK-LABEL: store_barrier_store:
; CHECK: stg
; CHECK-NOT: stg
; CHECK: barrier
; CHECK-NEXT: stg
define void @store_barrier_store(ptr addrspace(1) %p) {
  store i32 1, ptr addrspace(1) %p
  call void @__trax_barrier()
  store i32 2, ptr addrspace(1) %p
  ret void
}
; IR-LABEL: @store_printi_store(
; IR-NOT: store i32 1
; IR: store i32 2
define void @store_printi_store(ptr addrspace(1) %p) {
  store i32 1, ptr addrspace(1) %p
  call void @__trax_printi(i32 0)
  store i32 2, ptr addrspace(1) %p
  ret void
}

; Another thread may write the word before the barrier opens: the load is not replaced by
; the value stored.
; IR-LABEL: @store_barrier_load(
; IR: call void @__trax_barrier()
; IR-NEXT: %v = load i32, ptr addrspace(1) %p
; IR-NEXT: ret i32 %v
; CHECK-LABEL: store_barrier_load:
; CHECK: stg
; CHECK: barrier
; CHECK-NEXT: ldg
define i32 @store_barrier_load(ptr addrspace(1) %p) {
  store i32 1, ptr addrspace(1) %p
  call void @__trax_barrier()
  %v = load i32, ptr addrspace(1) %p
  ret i32 %v
}
; IR-LABEL: @store_printi_load(
; IR-NOT: load
; IR: ret i32 1
define i32 @store_printi_load(ptr addrspace(1) %p) {
  store i32 1, ptr addrspace(1) %p
  call void @__trax_printi(i32 0)
  %v = load i32, ptr addrspace(1) %p
  ret i32 %v
}

; A load in a loop with a barrier is not hoisted out of it.
; IR-LABEL: @load_in_barrier_loop(
; IR: loop:
; IR: load i32, ptr addrspace(1) %p
; IR: call void @__trax_barrier()
; CHECK-LABEL: load_in_barrier_loop:
; CHECK: .LBB{{[0-9]+}}_1:
; CHECK: ldg
; CHECK: barrier
; CHECK: bne
define i32 @load_in_barrier_loop(ptr addrspace(1) %p, i32 %n) {
entry:
  br label %loop
loop:
  %i = phi i32 [ 0, %entry ], [ %i1, %loop ]
  %s = phi i32 [ 0, %entry ], [ %s1, %loop ]
  %v = load i32, ptr addrspace(1) %p
  %s1 = add i32 %s, %v
  call void @__trax_barrier()
  %i1 = add i32 %i, 1
  %c = icmp ne i32 %i1, %n
  br i1 %c, label %loop, label %exit
exit:
  ret i32 %s1
}
; IR-LABEL: @load_in_printi_loop(
; IR: entry:
; IR-NEXT: load i32, ptr addrspace(1) %p
; IR: loop:
; IR-NOT: load
; IR: exit:
define i32 @load_in_printi_loop(ptr addrspace(1) %p, i32 %n) {
entry:
  br label %loop
loop:
  %i = phi i32 [ 0, %entry ], [ %i1, %loop ]
  %s = phi i32 [ 0, %entry ], [ %s1, %loop ]
  %v = load i32, ptr addrspace(1) %p
  %s1 = add i32 %s, %v
  call void @__trax_printi(i32 0)
  %i1 = add i32 %i, 1
  %c = icmp ne i32 %i1, %n
  br i1 %c, label %loop, label %exit
exit:
  ret i32 %s1
}

; A critical section: the read-modify-write stays between semacq and semrel.
; IR-LABEL: @critical_section(
; IR-NEXT: call void @__trax_semacq(i32 3)
; IR-NEXT: %v = load i32, ptr addrspace(1) %p
; IR-NEXT: %w = add i32 %v, 1
; IR-NEXT: store i32 %w, ptr addrspace(1) %p
; IR-NEXT: call void @__trax_semrel(i32 3)
; IR-NEXT: %x = load i32, ptr addrspace(1) %p
; CHECK-LABEL: critical_section:
; CHECK: semacq
; CHECK-NEXT: ldg
; CHECK: stg
; CHECK-NEXT: semrel
; CHECK-NEXT: ldg
define i32 @critical_section(ptr addrspace(1) %p) {
  call void @__trax_semacq(i32 3)
  %v = load i32, ptr addrspace(1) %p
  %w = add i32 %v, 1
  store i32 %w, ptr addrspace(1) %p
  call void @__trax_semrel(i32 3)
  %x = load i32, ptr addrspace(1) %p
  ret i32 %x
}

; gincreset hands out work: what it orders is not reused across it.
; IR-LABEL: @gincreset_orders(
; IR: store i32 1, ptr addrspace(1) %p
; IR-NEXT: %k = call i32 @__trax_gincreset(i32 0, i32 100)
; IR-NEXT: %v = load i32, ptr addrspace(1) %p
define i32 @gincreset_orders(ptr addrspace(1) %p) {
  store i32 1, ptr addrspace(1) %p
  %k = call i32 @__trax_gincreset(i32 0, i32 100)
  %v = load i32, ptr addrspace(1) %p
  %r = add i32 %v, %k
  ret i32 %r
}
