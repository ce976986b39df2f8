; Local store (address space 0): every load/store width with folded offsets, and
; program globals through %hi/%lo. Global memory (address space 1, pointers = 4 x word
; address): ldg/stg with the shift folded and byte offsets turned into word offsets.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

@counter = global i32 0
@table = global [64 x float] zeroinitializer

define i32 @lw(ptr %p) {
; CHECK-LABEL: lw:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw a0, 20(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %q = getelementptr i32, ptr %p, i32 5
  %v = load i32, ptr %q
  ret i32 %v
}
define i32 @lb(ptr %p) {
; CHECK-LABEL: lb:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lb a0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = load i8, ptr %p
  %r = sext i8 %v to i32
  ret i32 %r
}
define i32 @lbu(ptr %p) {
; CHECK-LABEL: lbu:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lbu a0, -3(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %q = getelementptr i8, ptr %p, i32 -3
  %v = load i8, ptr %q
  %r = zext i8 %v to i32
  ret i32 %r
}
define i32 @lh(ptr %p) {
; CHECK-LABEL: lh:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lh a0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = load i16, ptr %p
  %r = sext i16 %v to i32
  ret i32 %r
}
define i32 @lhu(ptr %p) {
; CHECK-LABEL: lhu:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lhu a0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = load i16, ptr %p
  %r = zext i16 %v to i32
  ret i32 %r
}
define float @lw_f32(ptr %p) {
; CHECK-LABEL: lw_f32:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = load float, ptr %p
  ret float %v
}
define void @stores(ptr %p, i32 %v, float %f) {
; CHECK-LABEL: stores:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sb a1, 0(a0)
; CHECK-NEXT: sh a1, 2(a0)
; CHECK-NEXT: sw a1, 4(a0)
; CHECK-NEXT: sw t0, 8(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %t8 = trunc i32 %v to i8
  store i8 %t8, ptr %p
  %q = getelementptr i8, ptr %p, i32 2
  %t16 = trunc i32 %v to i16
  store i16 %t16, ptr %q
  %r = getelementptr i8, ptr %p, i32 4
  store i32 %v, ptr %r
  %s = getelementptr i8, ptr %p, i32 8
  store float %f, ptr %s
  ret void
}
define i32 @global_var() {
; CHECK-LABEL: global_var:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, %hi(counter)
; CHECK-NEXT: lw a0, %lo(counter)(t0)
; CHECK-NEXT: addi t1, a0, 1
; CHECK-NEXT: sw t1, %lo(counter)(t0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = load i32, ptr @counter
  %n = add i32 %v, 1
  store i32 %n, ptr @counter
  ret i32 %v
}
define ptr @global_addr() {
; CHECK-LABEL: global_addr:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, %hi(table+12)
; CHECK-NEXT: addi a0, t0, %lo(table+12)
; CHECK-NEXT: jalr zero, ra, 0
  ret ptr getelementptr ([64 x float], ptr @table, i32 0, i32 3)
}
define float @global_index(i32 %i) {
; CHECK-LABEL: global_index:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, %hi(table)
; CHECK-NEXT: slli t1, a0, 2
; CHECK-NEXT: addi t0, t0, %lo(table)
; CHECK-NEXT: add t0, t1, t0
; CHECK-NEXT: lw t0, 0(t0)
; CHECK-NEXT: jalr zero, ra, 0
  %p = getelementptr [64 x float], ptr @table, i32 0, i32 %i
  %v = load float, ptr %p
  ret float %v
}

; loadi(base, 3) as the runtime writes it: *(int as(1)*)((base + 3) * 4)
define i32 @loadi(i32 %base) {
; CHECK-LABEL: loadi:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: ldg a0, 3(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %w = add i32 %base, 3
  %a = shl i32 %w, 2
  %p = inttoptr i32 %a to ptr addrspace(1)
  %v = load i32, ptr addrspace(1) %p
  ret i32 %v
}
define float @loadf_ptr(ptr addrspace(1) %p) {
; CHECK-LABEL: loadf_ptr:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: ldg t0, 2(t0)
; CHECK-NEXT: jalr zero, ra, 0
  %q = getelementptr float, ptr addrspace(1) %p, i32 2
  %v = load float, ptr addrspace(1) %q
  ret float %v
}
define void @storef(float %v, i32 %base, i32 %i) {
; CHECK-LABEL: storef:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: add t1, a0, a1
; CHECK-NEXT: stg t0, 0(t1)
; CHECK-NEXT: jalr zero, ra, 0
  %w = add i32 %base, %i
  %a = shl i32 %w, 2
  %p = inttoptr i32 %a to ptr addrspace(1)
  store float %v, ptr addrspace(1) %p
  ret void
}
define i32 @load_absolute() {
; CHECK-LABEL: load_absolute:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: ldg a0, 7(zero)
; CHECK-NEXT: jalr zero, ra, 0
  %v = load i32, ptr addrspace(1) inttoptr (i32 28 to ptr addrspace(1))
  ret i32 %v
}
