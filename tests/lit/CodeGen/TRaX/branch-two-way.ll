; A two-way branch written by insertBranch: block placement puts the unlikely %cold block
; between %body and %exit, so %body ends in a conditional branch back to %loop and an
; unconditional one to %exit, and %cold in a conditional branch to %loop and a jump to
; %body (both targets elsewhere). Without the second branch (insertBranch emitting only the
; conditional one, a mutant no other CodeGen test noticed) %body would fall into %cold.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

define i32 @two_way(i32 %n, ptr %p) {
; CHECK-LABEL: two_way:
; CHECK-NEXT: # %bb.0: # %entry
; CHECK-NEXT: addi t0, zero, 100
; CHECK-NEXT: .LBB0_1: # %loop
; CHECK: lw t2, 0(a1)
; CHECK-NEXT: addi t1, a0, 0
; CHECK-NEXT: beq t2, zero, .LBB0_3
; CHECK-NEXT: .LBB0_2: # %body
; CHECK: addi a0, t1, -1
; CHECK-NEXT: bne a0, zero, .LBB0_1
; CHECK-NEXT: jal zero, .LBB0_4
; CHECK-NEXT: .LBB0_3: # %cold
; CHECK: addi a0, t1, 7
; CHECK-NEXT: sw a0, 0(a1)
; CHECK-NEXT: blt a0, t0, .LBB0_1
; CHECK-NEXT: jal zero, .LBB0_2
; CHECK-NEXT: .LBB0_4: # %exit
; CHECK-NEXT: jalr zero, ra, 0
entry:
  br label %loop
loop:
  %i = phi i32 [ %n, %entry ], [ %i1, %body ], [ %i2, %cold ]
  %v = load volatile i32, ptr %p
  %c = icmp eq i32 %v, 0
  br i1 %c, label %cold, label %body, !prof !0
body:
  %i1 = add i32 %i, -1
  %d = icmp eq i32 %i1, 0
  br i1 %d, label %exit, label %loop
cold:
  %i2 = add i32 %i, 7
  store volatile i32 %i2, ptr %p
  %e = icmp slt i32 %i2, 100
  br i1 %e, label %loop, label %body
exit:
  ret i32 %i1
}
!0 = !{!"branch_weights", i32 1, i32 1000}
