; Each reserved __trax_* function becomes its one instruction: never a call, never a
; frame (no ra spill), with the signatures and attributes of docs/backend.md.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s
; RUN: %llc -verify-machineinstrs -mattr=+approx < %s | FileCheck %s --check-prefix=APPROX

declare i32 @__trax_threadid() nounwind willreturn memory(none)
declare i32 @__trax_coreid() nounwind willreturn memory(none)
declare i32 @__trax_l2id() nounwind willreturn memory(none)
declare float @__trax_rsqrt(float) nounwind willreturn memory(none)
declare float @__trax_rcp(float) nounwind willreturn memory(none)
declare float @__trax_rand() nounwind willreturn memory(inaccessiblemem: readwrite)
declare i32 @__trax_clock() nounwind willreturn memory(inaccessiblemem: readwrite)
declare void @__trax_printi(i32) nounwind willreturn memory(inaccessiblemem: readwrite)
declare void @__trax_printf(float) nounwind willreturn memory(inaccessiblemem: readwrite)
declare void @__trax_print(ptr, ptr) nounwind willreturn memory(argmem: read, inaccessiblemem: readwrite)
declare void @__trax_barrier() nounwind
declare void @__trax_semacq(i32) nounwind
declare void @__trax_semrel(i32) nounwind
declare i32 @__trax_gincreset(i32, i32) nounwind
declare void @__trax_halt() noreturn nounwind

define i32 @ids() {
; APPROX-LABEL: ids:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: threadid t0
; APPROX-NEXT: coreid t1
; APPROX-NEXT: l2id t2
; APPROX-NEXT: add t0, t0, t1
; APPROX-NEXT: add a0, t0, t2
; APPROX-NEXT: jalr zero, ra, 0
; CHECK-LABEL: ids:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: threadid t0
; CHECK-NEXT: coreid t1
; CHECK-NEXT: l2id t2
; CHECK-NEXT: add t0, t0, t1
; CHECK-NEXT: add a0, t0, t2
; CHECK-NEXT: jalr zero, ra, 0
  %t = call i32 @__trax_threadid()
  %c = call i32 @__trax_coreid()
  %l = call i32 @__trax_l2id()
  %a = add i32 %t, %c
  %r = add i32 %a, %l
  ret i32 %r
}
define float @special(float %x) {
; APPROX-LABEL: special:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: frsqrta t0, t0
; APPROX-NEXT: frcpa t0, t0
; APPROX-NEXT: jalr zero, ra, 0
; CHECK-LABEL: special:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: frsqrt t0, t0
; CHECK-NEXT: frcp t0, t0
; CHECK-NEXT: jalr zero, ra, 0
  %a = call float @__trax_rsqrt(float %x)
  %b = call float @__trax_rcp(float %a)
  ret float %b
}
; Two rand calls are two instructions (hidden state), and they stay in order.
define float @rand2() {
; APPROX-LABEL: rand2:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: rand t0
; APPROX-NEXT: rand t1
; APPROX-NEXT: fsub t0, t0, t1
; APPROX-NEXT: jalr zero, ra, 0
; CHECK-LABEL: rand2:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: rand t0
; CHECK-NEXT: rand t1
; CHECK-NEXT: fsub t0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  %a = call float @__trax_rand()
  %b = call float @__trax_rand()
  %r = fsub float %a, %b
  ret float %r
}
define i32 @clock() {
; APPROX-LABEL: clock:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: clock a0
; APPROX-NEXT: jalr zero, ra, 0
; CHECK-LABEL: clock:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: clock a0
; CHECK-NEXT: jalr zero, ra, 0
  %c = call i32 @__trax_clock()
  ret i32 %c
}
define void @printing(i32 %i, float %f, ptr %fmt, ptr %args) {
; APPROX-LABEL: printing:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: printi a0
; APPROX-NEXT: printf t0
; APPROX-NEXT: print a1, a2
; APPROX-NEXT: jalr zero, ra, 0
; CHECK-LABEL: printing:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: printi a0
; CHECK-NEXT: printf t0
; CHECK-NEXT: print a1, a2
; CHECK-NEXT: jalr zero, ra, 0
  call void @__trax_printi(i32 %i)
  call void @__trax_printf(float %f)
  call void @__trax_print(ptr %fmt, ptr %args)
  ret void
}
define void @sync(i32 %s) {
; APPROX-LABEL: sync:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: semacq (a0)
; APPROX-NEXT: barrier
; APPROX-NEXT: semrel (a0)
; APPROX-NEXT: jalr zero, ra, 0
; CHECK-LABEL: sync:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: semacq (a0)
; CHECK-NEXT: barrier
; CHECK-NEXT: semrel (a0)
; CHECK-NEXT: jalr zero, ra, 0
  call void @__trax_semacq(i32 %s)
  call void @__trax_barrier()
  call void @__trax_semrel(i32 %s)
  ret void
}
define i32 @next_pixel(i32 %limit) {
; APPROX-LABEL: next_pixel:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: addi t0, zero, 1
; APPROX-NEXT: gincreset a0, a0, (t0)
; APPROX-NEXT: jalr zero, ra, 0
; CHECK-LABEL: next_pixel:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi t0, zero, 1
; CHECK-NEXT: gincreset a0, a0, (t0)
; CHECK-NEXT: jalr zero, ra, 0
  %p = call i32 @__trax_gincreset(i32 1, i32 %limit)
  ret i32 %p
}
define void @stop() {
; APPROX-LABEL: stop:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: halt
; CHECK-LABEL: stop:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: halt
  call void @__trax_halt()
  unreachable
}
