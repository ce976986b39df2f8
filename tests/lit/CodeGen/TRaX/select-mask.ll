; A select between a value and 0 or -1 on a condition already in a register (a
; floating-point compare, a boolean argument) becomes mask arithmetic without a branch:
; c ? x : 0 is (0 - c) & x, c ? 0 : y is (c - 1) & y, c ? -1 : y is (0 - c) | y and
; c ? x : -1 is (c - 1) | x. Selects on one condition share the mask. An integer compare
; keeps its diamond, whose branch tests the compare itself. The E2E run checks the values.
; REQUIRES: trax-backend, trax-llc, trax-as, trax-ld, trax-sim
; RUN: %llc -O2 -verify-machineinstrs < %s | FileCheck %s
; RUN: trax-llc -O2 -filetype=obj %s -o %t.o
; RUN: trax-as %S/../../E2E/Inputs/start.s -o %t.start.o
; RUN: trax-ld %t.start.o %t.o -o %t.exe
; RUN: trax-sim --tms 1 --tps 1 -q %t.exe | FileCheck %s --check-prefix=OUT

define i32 @set_or_zero(float %a, float %b, i32 %x) {
; CHECK-LABEL: set_or_zero:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: flt t0, t0, t1
; CHECK-NEXT: sub t0, zero, t0
; CHECK-NEXT: and a0, t0, a0
; CHECK-NEXT: jalr zero, ra, 0
  %c = fcmp olt float %a, %b
  %r = select i1 %c, i32 %x, i32 0
  ret i32 %r
}

define i32 @zero_or_value(i1 %c, i32 %y) {
; CHECK-LABEL: zero_or_value:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: andi t0, a0, 1
; CHECK-NEXT: addi t0, t0, -1
; CHECK-NEXT: and a0, t0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %r = select i1 %c, i32 0, i32 %y
  ret i32 %r
}

define i32 @ones_or_value(i1 %c, i32 %y) {
; CHECK-LABEL: ones_or_value:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: andi t0, a0, 1
; CHECK-NEXT: sub t0, zero, t0
; CHECK-NEXT: or a0, t0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %r = select i1 %c, i32 -1, i32 %y
  ret i32 %r
}

define i32 @value_or_ones(i1 %c, i32 %x) {
; CHECK-LABEL: value_or_ones:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: andi t0, a0, 1
; CHECK-NEXT: addi t0, t0, -1
; CHECK-NEXT: or a0, t0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %r = select i1 %c, i32 %x, i32 -1
  ret i32 %r
}

define i64 @both_halves(float %a, float %b, i64 %x) {
; CHECK-LABEL: both_halves:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: flt t0, t0, t1
; CHECK-NEXT: sub t0, zero, t0
; CHECK-NEXT: and a0, t0, a0
; CHECK-NEXT: and a1, t0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %c = fcmp olt float %a, %b
  %r = select i1 %c, i64 %x, i64 0
  ret i64 %r
}

define i32 @integer_compare(i32 %a, i32 %b, i32 %x) {
; CHECK-LABEL: integer_compare:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: blt a0, a1, .LBB5_2
; CHECK-NEXT: # %bb.1:
; CHECK-NEXT: addi a2, zero, 0
; CHECK-NEXT: .LBB5_2:
; CHECK-NEXT: addi a0, a2, 0
; CHECK-NEXT: jalr zero, ra, 0
  %c = icmp slt i32 %a, %b
  %r = select i1 %c, i32 %x, i32 0
  ret i32 %r
}

declare void @__trax_printi(i32)

define void @trax_main() {
; CHECK-LABEL: trax_main:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: lui t0, 260096
; CHECK-NEXT: lui t1, 262144
; CHECK-NEXT: addi a0, zero, 7
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, set_or_zero
; CHECK-NEXT: printi a0
; CHECK-NEXT: lui t0, 263168
; CHECK-NEXT: lui t1, 262144
; CHECK-NEXT: addi a0, zero, 7
; CHECK-NEXT: jal ra, set_or_zero
; CHECK-NEXT: printi a0
; CHECK-NEXT: addi a0, zero, 1
; CHECK-NEXT: addi a1, zero, 9
; CHECK-NEXT: jal ra, zero_or_value
; CHECK-NEXT: printi a0
; CHECK-NEXT: addi a1, zero, 9
; CHECK-NEXT: addi a0, zero, 0
; CHECK-NEXT: jal ra, zero_or_value
; CHECK-NEXT: printi a0
; CHECK-NEXT: addi a0, zero, 1
; CHECK-NEXT: addi a1, zero, 9
; CHECK-NEXT: jal ra, ones_or_value
; CHECK-NEXT: printi a0
; CHECK-NEXT: addi a1, zero, 9
; CHECK-NEXT: addi a0, zero, 0
; CHECK-NEXT: jal ra, ones_or_value
; CHECK-NEXT: printi a0
; CHECK-NEXT: addi a0, zero, 1
; CHECK-NEXT: addi a1, zero, 9
; CHECK-NEXT: jal ra, value_or_ones
; CHECK-NEXT: printi a0
; CHECK-NEXT: addi a1, zero, 9
; CHECK-NEXT: addi a0, zero, 0
; CHECK-NEXT: jal ra, value_or_ones
; CHECK-NEXT: printi a0
; CHECK-NEXT: lui t0, 260096
; CHECK-NEXT: lui t1, 262144
; CHECK-NEXT: addi a0, zero, 5
; CHECK-NEXT: addi a1, zero, 3
; CHECK-NEXT: jal ra, both_halves
; CHECK-NEXT: printi a0
; CHECK-NEXT: printi a1
; CHECK-NEXT: lui t0, 262144
; CHECK-NEXT: lui t1, 260096
; CHECK-NEXT: addi a0, zero, 5
; CHECK-NEXT: addi a1, zero, 3
; CHECK-NEXT: jal ra, both_halves
; CHECK-NEXT: printi a0
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %r1 = call i32 @set_or_zero(float 1.0, float 2.0, i32 7)
  call void @__trax_printi(i32 %r1)
  %r2 = call i32 @set_or_zero(float 3.0, float 2.0, i32 7)
  call void @__trax_printi(i32 %r2)
  %r3 = call i32 @zero_or_value(i1 true, i32 9)
  call void @__trax_printi(i32 %r3)
  %r4 = call i32 @zero_or_value(i1 false, i32 9)
  call void @__trax_printi(i32 %r4)
  %r5 = call i32 @ones_or_value(i1 true, i32 9)
  call void @__trax_printi(i32 %r5)
  %r6 = call i32 @ones_or_value(i1 false, i32 9)
  call void @__trax_printi(i32 %r6)
  %r7 = call i32 @value_or_ones(i1 true, i32 9)
  call void @__trax_printi(i32 %r7)
  %r8 = call i32 @value_or_ones(i1 false, i32 9)
  call void @__trax_printi(i32 %r8)
  %r9 = call i64 @both_halves(float 1.0, float 2.0, i64 12884901893)
  %lo = trunc i64 %r9 to i32
  %hi64 = lshr i64 %r9, 32
  %hi = trunc i64 %hi64 to i32
  call void @__trax_printi(i32 %lo)
  call void @__trax_printi(i32 %hi)
  %r10 = call i64 @both_halves(float 2.0, float 1.0, i64 12884901893)
  %lo2 = trunc i64 %r10 to i32
  call void @__trax_printi(i32 %lo2)
  ret void
}
; OUT: 7
; OUT-NEXT: 0
; OUT-NEXT: 0
; OUT-NEXT: 9
; OUT-NEXT: -1
; OUT-NEXT: 9
; OUT-NEXT: 9
; OUT-NEXT: -1
; OUT-NEXT: 5
; OUT-NEXT: 3
; OUT-NEXT: 0
; OUT-NOT: {{.}}
