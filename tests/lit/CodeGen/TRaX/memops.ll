; memcpy, memmove and memset: up to 8 stores inline (word, half-word or byte stores as the
; alignment allows), larger or variable sizes a call into the runtime's memcpy, memmove or
; memset (runtime/lib/memory.cpp; tests/lit/E2E/memops.ll links and runs them).
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

declare void @llvm.memcpy.p0.p0.i32(ptr, ptr, i32, i1)
declare void @llvm.memmove.p0.p0.i32(ptr, ptr, i32, i1)
declare void @llvm.memset.p0.i32(ptr, i8, i32, i1)

define void @memcpy_words(ptr %d, ptr %s) {
; CHECK-LABEL: memcpy_words:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t0, 28(a1)
; CHECK-NEXT: sw t0, 28(a0)
; CHECK-NEXT: lw t0, 24(a1)
; CHECK-NEXT: sw t0, 24(a0)
; CHECK-NEXT: lw t0, 20(a1)
; CHECK-NEXT: sw t0, 20(a0)
; CHECK-NEXT: lw t0, 16(a1)
; CHECK-NEXT: sw t0, 16(a0)
; CHECK-NEXT: lw t0, 12(a1)
; CHECK-NEXT: sw t0, 12(a0)
; CHECK-NEXT: lw t0, 8(a1)
; CHECK-NEXT: sw t0, 8(a0)
; CHECK-NEXT: lw t0, 4(a1)
; CHECK-NEXT: sw t0, 4(a0)
; CHECK-NEXT: lw t0, 0(a1)
; CHECK-NEXT: sw t0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memcpy.p0.p0.i32(ptr align 4 %d, ptr align 4 %s, i32 32, i1 false)
  ret void
}
define void @memcpy_nine_words(ptr %d, ptr %s) {
; CHECK-LABEL: memcpy_nine_words:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi a2, zero, 36
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, memcpy
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memcpy.p0.p0.i32(ptr align 4 %d, ptr align 4 %s, i32 36, i1 false)
  ret void
}
define void @memcpy_bytes(ptr %d, ptr %s) {
; CHECK-LABEL: memcpy_bytes:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lbu t0, 6(a1)
; CHECK-NEXT: sb t0, 6(a0)
; CHECK-NEXT: lbu t0, 5(a1)
; CHECK-NEXT: sb t0, 5(a0)
; CHECK-NEXT: lbu t0, 4(a1)
; CHECK-NEXT: sb t0, 4(a0)
; CHECK-NEXT: lbu t0, 3(a1)
; CHECK-NEXT: sb t0, 3(a0)
; CHECK-NEXT: lbu t0, 2(a1)
; CHECK-NEXT: sb t0, 2(a0)
; CHECK-NEXT: lbu t0, 1(a1)
; CHECK-NEXT: sb t0, 1(a0)
; CHECK-NEXT: lbu t0, 0(a1)
; CHECK-NEXT: sb t0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memcpy.p0.p0.i32(ptr align 1 %d, ptr align 1 %s, i32 7, i1 false)
  ret void
}
define void @memcpy_halves(ptr %d, ptr %s) {
; CHECK-LABEL: memcpy_halves:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lhu t0, 4(a1)
; CHECK-NEXT: sh t0, 4(a0)
; CHECK-NEXT: lhu t0, 2(a1)
; CHECK-NEXT: sh t0, 2(a0)
; CHECK-NEXT: lhu t0, 0(a1)
; CHECK-NEXT: sh t0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memcpy.p0.p0.i32(ptr align 2 %d, ptr align 2 %s, i32 6, i1 false)
  ret void
}
define void @memcpy_unaligned_large(ptr %d, ptr %s) {
; CHECK-LABEL: memcpy_unaligned_large:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi a2, zero, 9
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, memcpy
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memcpy.p0.p0.i32(ptr align 1 %d, ptr align 1 %s, i32 9, i1 false)
  ret void
}
define void @memcpy_variable(ptr %d, ptr %s, i32 %n) {
; CHECK-LABEL: memcpy_variable:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, memcpy
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memcpy.p0.p0.i32(ptr align 4 %d, ptr align 4 %s, i32 %n, i1 false)
  ret void
}
define void @memmove_small(ptr %d, ptr %s) {
; CHECK-LABEL: memmove_small:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t0, 0(a1)
; CHECK-NEXT: lw t1, 4(a1)
; CHECK-NEXT: lw t2, 8(a1)
; CHECK-NEXT: sw t2, 8(a0)
; CHECK-NEXT: sw t1, 4(a0)
; CHECK-NEXT: sw t0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memmove.p0.p0.i32(ptr align 4 %d, ptr align 4 %s, i32 12, i1 false)
  ret void
}
define void @memmove_large(ptr %d, ptr %s) {
; CHECK-LABEL: memmove_large:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi a2, zero, 400
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, memmove
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memmove.p0.p0.i32(ptr align 4 %d, ptr align 4 %s, i32 400, i1 false)
  ret void
}
define void @memset_zero(ptr %d) {
; CHECK-LABEL: memset_zero:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sw zero, 12(a0)
; CHECK-NEXT: sw zero, 8(a0)
; CHECK-NEXT: sw zero, 4(a0)
; CHECK-NEXT: sw zero, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memset.p0.i32(ptr align 4 %d, i8 0, i32 16, i1 false)
  ret void
}
define void @memset_pattern(ptr %d) {
; CHECK-LABEL: memset_pattern:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 703162
; CHECK-NEXT: addi t0, t0, 2987
; CHECK-NEXT: sw t0, 4(a0)
; CHECK-NEXT: sw t0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memset.p0.i32(ptr align 4 %d, i8 171, i32 8, i1 false)
  ret void
}
define void @memset_large(ptr %d, i8 %v) {
; CHECK-LABEL: memset_large:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi a2, zero, 256
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, memset
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  call void @llvm.memset.p0.i32(ptr align 4 %d, i8 %v, i32 256, i1 false)
  ret void
}
