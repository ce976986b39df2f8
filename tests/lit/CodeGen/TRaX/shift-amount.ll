; Register shifts read only the low 5 bits of the amount (docs/isa.md), so the selector
; drops what cannot change those bits: a mask with its low 5 bits set, a multiple of 32
; added, 32k - x (a negation) and 32k - 1 - x (a complement). A funnel shift (the
; halves of a 64-bit shift in the runtime's __ashldi3 and friends), expanded with such
; amounts, needs no mask at all. A constant amount stays an immediate shift, and a mask
; that clears low bits stays.
; REQUIRES: trax-backend
; RUN: %llc -O2 -verify-machineinstrs < %s | FileCheck %s

define i32 @masked(i32 %a, i32 %b) {
; CHECK-LABEL: masked:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sll a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %m = and i32 %b, 31
  %r = shl i32 %a, %m
  ret i32 %r
}

define i32 @masked_wide(i32 %a, i32 %b) {
; CHECK-LABEL: masked_wide:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srl a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %m = and i32 %b, 255
  %r = lshr i32 %a, %m
  ret i32 %r
}

define i32 @plus_32(i32 %a, i32 %b) {
; CHECK-LABEL: plus_32:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sra a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %m = add i32 %b, 32
  %r = ashr i32 %a, %m
  ret i32 %r
}

define i32 @minus_from_32(i32 %a, i32 %b) {
; CHECK-LABEL: minus_from_32:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sub t0, zero, a1
; CHECK-NEXT: sll a0, a0, t0
; CHECK-NEXT: jalr zero, ra, 0
  %m = sub i32 32, %b
  %r = shl i32 %a, %m
  ret i32 %r
}

define i32 @minus_from_31(i32 %a, i32 %b) {
; CHECK-LABEL: minus_from_31:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: xori t0, a1, -1
; CHECK-NEXT: srl a0, a0, t0
; CHECK-NEXT: jalr zero, ra, 0
  %m = sub i32 31, %b
  %r = lshr i32 %a, %m
  ret i32 %r
}

define i32 @mask_clears_bits(i32 %a, i32 %b) {
; CHECK-LABEL: mask_clears_bits:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: andi t0, a1, 15
; CHECK-NEXT: sll a0, a0, t0
; CHECK-NEXT: jalr zero, ra, 0
  %m = and i32 %b, 15
  %r = shl i32 %a, %m
  ret i32 %r
}

define i32 @constant(i32 %a) {
; CHECK-LABEL: constant:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slli a0, a0, 7
; CHECK-NEXT: jalr zero, ra, 0
  %r = shl i32 %a, 7
  ret i32 %r
}

define i32 @funnel(i32 %hi, i32 %lo, i32 %n) {
; CHECK-LABEL: funnel:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: xori t1, a2, -1
; CHECK-NEXT: srli t2, a1, 1
; CHECK-NEXT: sll t0, a0, a2
; CHECK-NEXT: srl t1, t2, t1
; CHECK-NEXT: or a0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  %r = call i32 @llvm.fshl.i32(i32 %hi, i32 %lo, i32 %n)
  ret i32 %r
}
declare i32 @llvm.fshl.i32(i32, i32, i32)
