; Compare-and-branch selection, loops with clean fall-throughs (analyzeBranch), and
; select as a branch diamond (TRaX has no conditional move).
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

declare void @f()
declare void @g()

define void @beq(i32 %a, i32 %b) {
; CHECK-LABEL: beq:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: bne a0, a1, .LBB0_2
; CHECK-NEXT: # %bb.1: # %t
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, f
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: .LBB0_2: # %e
; CHECK-NEXT: jalr zero, ra, 0
  %c = icmp eq i32 %a, %b
  br i1 %c, label %t, label %e
t:
  call void @f()
  br label %e
e:
  ret void
}
define void @sgt_swapped(i32 %a, i32 %b) {
; CHECK-LABEL: sgt_swapped:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: bge a1, a0, .LBB1_2
; CHECK-NEXT: # %bb.1: # %t
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, f
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: .LBB1_2: # %e
; CHECK-NEXT: jalr zero, ra, 0
  %c = icmp sgt i32 %a, %b
  br i1 %c, label %t, label %e
t:
  call void @f()
  br label %e
e:
  ret void
}
define void @ule_swapped(i32 %a, i32 %b) {
; CHECK-LABEL: ule_swapped:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: bltu a1, a0, .LBB2_2
; CHECK-NEXT: # %bb.1: # %t
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, f
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: .LBB2_2: # %e
; CHECK-NEXT: jalr zero, ra, 0
  %c = icmp ule i32 %a, %b
  br i1 %c, label %t, label %e
t:
  call void @f()
  br label %e
e:
  ret void
}
define void @ifelse(i32 %a) {
; CHECK-LABEL: ifelse:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: blt a0, zero, .LBB3_2
; CHECK-NEXT: # %bb.1: # %f
; CHECK-NEXT: jal ra, g
; CHECK-NEXT: jal zero, .LBB3_3
; CHECK-NEXT: .LBB3_2: # %t
; CHECK-NEXT: jal ra, f
; CHECK-NEXT: .LBB3_3: # %e
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %c = icmp slt i32 %a, 0
  br i1 %c, label %t, label %f
t:
  call void @f()
  br label %e
f:
  call void @g()
  br label %e
e:
  ret void
}
define void @fbranch(float %a, float %b) {
; CHECK-LABEL: fbranch:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: flt t0, t0, t1
; CHECK-NEXT: beq t0, zero, .LBB4_2
; CHECK-NEXT: # %bb.1: # %t
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, f
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: .LBB4_2: # %e
; CHECK-NEXT: jalr zero, ra, 0
  %c = fcmp olt float %a, %b
  br i1 %c, label %t, label %e
t:
  call void @f()
  br label %e
e:
  ret void
}
define i32 @countdown(i32 %n) {
; CHECK-LABEL: countdown:
; CHECK-NEXT: # %bb.0: # %entry
; CHECK-NEXT: addi t0, zero, 0
; CHECK-NEXT: .LBB5_1: # %loop
; CHECK: add t0, t0, a0
; CHECK-NEXT: addi a0, a0, -1
; CHECK-NEXT: bne a0, zero, .LBB5_1
; CHECK-NEXT: # %bb.2: # %exit
; CHECK-NEXT: addi a0, t0, 0
; CHECK-NEXT: jalr zero, ra, 0
entry:
  br label %loop
loop:
  %i = phi i32 [ %n, %entry ], [ %i1, %loop ]
  %s = phi i32 [ 0, %entry ], [ %s1, %loop ]
  %s1 = add i32 %s, %i
  %i1 = add i32 %i, -1
  %c = icmp ne i32 %i1, 0
  br i1 %c, label %loop, label %exit
exit:
  ret i32 %s1
}
define i32 @select_i32(i32 %a, i32 %b, i32 %x, i32 %y) {
; CHECK-LABEL: select_i32:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: bltu a0, a1, .LBB6_2
; CHECK-NEXT: # %bb.1:
; CHECK-NEXT: addi a2, a3, 0
; CHECK-NEXT: .LBB6_2:
; CHECK-NEXT: addi a0, a2, 0
; CHECK-NEXT: jalr zero, ra, 0
  %c = icmp ult i32 %a, %b
  %r = select i1 %c, i32 %x, i32 %y
  ret i32 %r
}
define float @select_f32(float %a, float %b) {
; CHECK-LABEL: select_f32:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: flt t2, t0, t1
; CHECK-NEXT: bne t2, zero, .LBB7_2
; CHECK-NEXT: # %bb.1:
; CHECK-NEXT: addi t0, t1, 0
; CHECK-NEXT: .LBB7_2:
; CHECK-NEXT: jalr zero, ra, 0
  %c = fcmp olt float %a, %b
  %r = select i1 %c, float %a, float %b
  ret float %r
}
define i32 @select_bool(i1 %c, i32 %x, i32 %y) {
; CHECK-LABEL: select_bool:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: andi t0, a0, 1
; CHECK-NEXT: addi a0, a1, 0
; CHECK-NEXT: bne t0, zero, .LBB8_2
; CHECK-NEXT: # %bb.1:
; CHECK-NEXT: addi a0, a2, 0
; CHECK-NEXT: .LBB8_2:
; CHECK-NEXT: jalr zero, ra, 0
  %r = select i1 %c, i32 %x, i32 %y
  ret i32 %r
}
define i32 @switch(i32 %a) {
; CHECK-LABEL: switch:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi t0, zero, 4
; CHECK-NEXT: bltu t0, a0, .LBB9_7
; CHECK-NEXT: # %bb.1:
; CHECK-NEXT: lui t1, %hi(.LJTI9_0)
; CHECK-NEXT: slli t0, a0, 2
; CHECK-NEXT: addi t1, t1, %lo(.LJTI9_0)
; CHECK-NEXT: add t0, t0, t1
; CHECK-NEXT: lw t0, 0(t0)
; CHECK-NEXT: jalr zero, t0, 0
; CHECK-NEXT: .LBB9_2: # %c0
; CHECK-NEXT: addi a0, zero, 10
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .LBB9_3: # %c4
; CHECK-NEXT: addi a0, zero, 54
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .LBB9_4: # %c2
; CHECK-NEXT: addi a0, zero, 32
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .LBB9_5: # %c3
; CHECK-NEXT: addi a0, zero, 43
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .LBB9_6: # %c1
; CHECK-NEXT: addi a0, zero, 21
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .LBB9_7: # %d
; CHECK-NEXT: addi a0, zero, 0
; CHECK-NEXT: jalr zero, ra, 0
  switch i32 %a, label %d [ i32 0, label %c0
                            i32 1, label %c1
                            i32 2, label %c2
                            i32 3, label %c3
                            i32 4, label %c4 ]
c0: ret i32 10
c1: ret i32 21
c2: ret i32 32
c3: ret i32 43
c4: ret i32 54
d: ret i32 0
}
; An unordered compare TRaX lacks becomes a branch on the ordered one being false.
define float @select_uge(float %a, float %b) {
; CHECK-LABEL: select_uge:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: flt t2, t0, zero
; CHECK-NEXT: beq t2, zero, .LBB10_2
; CHECK-NEXT: # %bb.1:
; CHECK-NEXT: addi t0, t1, 0
; CHECK-NEXT: .LBB10_2:
; CHECK-NEXT: jalr zero, ra, 0
  %c = fcmp uge float %a, 0.0
  %r = select i1 %c, float %a, float %b
  ret float %r
}
