; Global registers (address space 2, pointer = 4 x register number) as atomics.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

define ptr addrspace(2) @reg(i32 %r) {
; CHECK-LABEL: reg:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slli a0, a0, 2
; CHECK-NEXT: jalr zero, ra, 0
  %a = shl i32 %r, 2
  %p = inttoptr i32 %a to ptr addrspace(2)
  ret ptr addrspace(2) %p
}
define i32 @atomicinc(i32 %r) {
; CHECK-LABEL: atomicinc:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, reg
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: ginc a0, (t0)
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %p = call ptr addrspace(2) @reg(i32 %r)
  %v = atomicrmw add ptr addrspace(2) %p, i32 1 seq_cst
  ret i32 %v
}
define i32 @atomicinc0() {
; CHECK-LABEL: atomicinc0:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: ginc a0, (zero)
; CHECK-NEXT: jalr zero, ra, 0
  %v = atomicrmw add ptr addrspace(2) null, i32 1 seq_cst
  ret i32 %v
}
define i32 @atomicdec(ptr addrspace(2) %p) {
; CHECK-LABEL: atomicdec:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: gdec a0, (t0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = atomicrmw sub ptr addrspace(2) %p, i32 1 seq_cst
  ret i32 %v
}
define i32 @atomicadd(ptr addrspace(2) %p, i32 %x) {
; CHECK-LABEL: atomicadd:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: gadd a0, a1, (t0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = atomicrmw add ptr addrspace(2) %p, i32 %x seq_cst
  ret i32 %v
}
define i32 @atomicsub(ptr addrspace(2) %p, i32 %x) {
; CHECK-LABEL: atomicsub:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: sub t1, zero, a1
; CHECK-NEXT: gadd a0, t1, (t0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = atomicrmw sub ptr addrspace(2) %p, i32 %x seq_cst
  ret i32 %v
}
define i32 @inc_wrap(ptr addrspace(2) %p, i32 %x) {
; CHECK-LABEL: inc_wrap:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: addi t1, a1, 1
; CHECK-NEXT: gincreset a0, t1, (t0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = atomicrmw uinc_wrap ptr addrspace(2) %p, i32 %x seq_cst
  ret i32 %v
}
define i32 @read(ptr addrspace(2) %p) {
; CHECK-LABEL: read:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: gread a0, (t0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = load atomic i32, ptr addrspace(2) %p seq_cst, align 4
  ret i32 %v
}
define void @set(ptr addrspace(2) %p, i32 %x) {
; CHECK-LABEL: set:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: gset a1, (t0)
; CHECK-NEXT: jalr zero, ra, 0
  store atomic i32 %x, ptr addrspace(2) %p seq_cst, align 4
  fence seq_cst
  ret void
}
