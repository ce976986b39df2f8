; Selects on the same condition share one compare-and-branch diamond (the slab test's
; "if (tNear > tFar) swap"): one flt and one branch, not a branch per select. A select
; that uses an earlier one's result gets a diamond of its own.
; REQUIRES: trax-backend
; RUN: %llc -O2 -verify-machineinstrs < %s | FileCheck %s

define float @swap_then_sub(float %a, float %b) {
; CHECK-LABEL: swap_then_sub:
; CHECK: flt [[C:[at][0-9]+]], t1, t0
; CHECK-COUNT-1: bne [[C]], zero,
; CHECK-NOT: bne
; CHECK-NOT: beq
; CHECK: fsub t0,
; CHECK-NEXT: jalr zero, ra, 0
  %c = fcmp ogt float %a, %b
  %lo = select i1 %c, float %b, float %a
  %hi = select i1 %c, float %a, float %b
  %d = fsub float %hi, %lo
  ret float %d
}

define i32 @chained(i32 %a, i32 %b, i32 %x) {
; CHECK-LABEL: chained:
; CHECK: {{bge|blt}} a0, a1,
; CHECK: {{bge|blt}} a0, a1,
; CHECK: jalr zero, ra, 0
  %c = icmp slt i32 %a, %b
  %s = select i1 %c, i32 %x, i32 %a
  %t = select i1 %c, i32 %s, i32 %b
  %r = add i32 %t, %s
  ret i32 %r
}
