; Integer arithmetic, logic and shifts, register and immediate forms; multiply and the
; divide unit.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

define i32 @add(i32 %a, i32 %b) { %r = add i32 %a, %b
; CHECK-LABEL: add:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: add a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @addi(i32 %a) { %r = add i32 %a, -8192
; CHECK-LABEL: addi:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, a0, -8192
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @add_big(i32 %a) { %r = add i32 %a, 8192
; CHECK-LABEL: add_big:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 2
; CHECK-NEXT: add a0, a0, t0
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @sub(i32 %a, i32 %b) { %r = sub i32 %a, %b
; CHECK-LABEL: sub:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sub a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @and(i32 %a, i32 %b) { %r = and i32 %a, %b
; CHECK-LABEL: and:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: and a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @andi(i32 %a) { %r = and i32 %a, 255
; CHECK-LABEL: andi:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: andi a0, a0, 255
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @or(i32 %a, i32 %b) { %r = or i32 %a, %b
; CHECK-LABEL: or:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: or a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @ori(i32 %a) { %r = or i32 %a, 8191
; CHECK-LABEL: ori:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: ori a0, a0, 8191
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @xor(i32 %a, i32 %b) { %r = xor i32 %a, %b
; CHECK-LABEL: xor:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: xor a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @xori(i32 %a) { %r = xor i32 %a, -1
; CHECK-LABEL: xori:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: xori a0, a0, -1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @sll(i32 %a, i32 %b) { %r = shl i32 %a, %b
; CHECK-LABEL: sll:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sll a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @slli(i32 %a) { %r = shl i32 %a, 31
; CHECK-LABEL: slli:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slli a0, a0, 31
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @srl(i32 %a, i32 %b) { %r = lshr i32 %a, %b
; CHECK-LABEL: srl:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srl a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @srli(i32 %a) { %r = lshr i32 %a, 3
; CHECK-LABEL: srli:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli a0, a0, 3
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @sra(i32 %a, i32 %b) { %r = ashr i32 %a, %b
; CHECK-LABEL: sra:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sra a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @srai(i32 %a) { %r = ashr i32 %a, 7
; CHECK-LABEL: srai:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srai a0, a0, 7
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @mul(i32 %a, i32 %b) { %r = mul i32 %a, %b
; CHECK-LABEL: mul:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: mul a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @mulh(i32 %a, i32 %b) {
; CHECK-LABEL: mulh:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: mulh a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %x = sext i32 %a to i64
  %y = sext i32 %b to i64
  %p = mul i64 %x, %y
  %h = lshr i64 %p, 32
  %r = trunc i64 %h to i32
  ret i32 %r
}
define i32 @mulhu(i32 %a, i32 %b) {
; CHECK-LABEL: mulhu:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: mulhu a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %x = zext i32 %a to i64
  %y = zext i32 %b to i64
  %p = mul i64 %x, %y
  %h = lshr i64 %p, 32
  %r = trunc i64 %h to i32
  ret i32 %r
}
define i32 @div(i32 %a, i32 %b) { %r = sdiv i32 %a, %b
; CHECK-LABEL: div:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: div a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @divu(i32 %a, i32 %b) { %r = udiv i32 %a, %b
; CHECK-LABEL: divu:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: divu a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @rem(i32 %a, i32 %b) { %r = srem i32 %a, %b
; CHECK-LABEL: rem:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: rem a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @remu(i32 %a, i32 %b) { %r = urem i32 %a, %b
; CHECK-LABEL: remu:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: remu a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @sext8(i32 %a) {
; CHECK-LABEL: sext8:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slli t0, a0, 24
; CHECK-NEXT: srai a0, t0, 24
; CHECK-NEXT: jalr zero, ra, 0
  %t = trunc i32 %a to i8
  %r = sext i8 %t to i32
  ret i32 %r
}
define i32 @zext16(i32 %a) {
; CHECK-LABEL: zext16:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 15
; CHECK-NEXT: addi t0, t0, 4095
; CHECK-NEXT: and a0, a0, t0
; CHECK-NEXT: jalr zero, ra, 0
  %t = trunc i32 %a to i16
  %r = zext i16 %t to i32
  ret i32 %r
}
define i64 @add64(i64 %a, i64 %b) { %r = add i64 %a, %b
; CHECK-LABEL: add64:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: add t0, a0, a2
; CHECK-NEXT: add t1, a1, a3
; CHECK-NEXT: sltu t2, t0, a0
; CHECK-NEXT: addi a0, t0, 0
; CHECK-NEXT: add a1, t1, t2
; CHECK-NEXT: jalr zero, ra, 0
  ret i64 %r }
