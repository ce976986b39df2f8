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

; Independent instructions between selects on one condition stay before the branch and
; the selects still share one diamond (a 64-bit select's halves, with the add of the
; other argument scheduled between); a call between them ends the group, since its
; argument register would be live across the diamond.
define i32 @around_independent(float %a, float %b, i32 %x, i32 %y, i32 %z, i32 %w) {
; CHECK-LABEL: around_independent:
; CHECK: flt [[C:[at][0-9]+]], t0, t1
; CHECK-NEXT: {{bne|beq}} [[C]], zero,
; CHECK-NOT: {{bne|beq}}
; CHECK: jalr zero, ra, 0
; CHECK-NOT: {{bne|beq}}
; CHECK: .Lfunc_end
  %c = fcmp olt float %a, %b
  %s1 = select i1 %c, i32 %x, i32 %y
  %m = mul i32 %z, %w
  %s2 = select i1 %c, i32 %y, i32 %m
  %r = add i32 %s1, %s2
  ret i32 %r
}

declare void @use(i32)

define i32 @call_between(float %a, float %b, i32 %x, i32 %y, i32 %z) {
; CHECK-LABEL: call_between:
; CHECK: bne
; CHECK: jal ra, use
; CHECK: bne
; CHECK: jalr zero, ra, 0
  %c = fcmp olt float %a, %b
  %s1 = select i1 %c, i32 %x, i32 %y
  call void @use(i32 %z)
  %s2 = select i1 %c, i32 %y, i32 %x
  %r = add i32 %s1, %s2
  ret i32 %r
}
