; Calls and returns: a0..a7 for any mix of i32/f32, then 4-byte stack slots; results
; in a0/a1; variadic arguments always on the stack and va_arg walking them; indirect
; calls; ra saved only when the function calls; sret through a hidden pointer.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

declare i32 @callee(i32, float, i32, float, i32, float, i32, float, i32, float)
declare i32 @vcallee(i32, ...)
declare { i32, i32, i32 } @big_result()

define i32 @leaf(i32 %a) {
; CHECK-LABEL: leaf:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, a0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = add i32 %a, 1
  ret i32 %r
}
define float @return_f32(float %a, float %b) {
; CHECK-LABEL: return_f32:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi t0, t1, 0
; CHECK-NEXT: jalr zero, ra, 0
  ret float %b
}
define i64 @return_i64(i64 %a) {
; CHECK-LABEL: return_i64:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: jalr zero, ra, 0
  ret i64 %a
}
define i32 @stack_args() {
; CHECK-LABEL: stack_args:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi a0, zero, 1
; CHECK-NEXT: lui t0, 260096
; CHECK-NEXT: addi a1, zero, 2
; CHECK-NEXT: lui t1, 262144
; CHECK-NEXT: addi a2, zero, 3
; CHECK-NEXT: lui t2, 263168
; CHECK-NEXT: addi a3, zero, 4
; CHECK-NEXT: lui t3, 264192
; CHECK-NEXT: addi a4, zero, 5
; CHECK-NEXT: lui t4, 264704
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, callee
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %r = call i32 @callee(i32 1, float 1.0, i32 2, float 2.0, i32 3, float 3.0, i32 4,
                        float 4.0, i32 5, float 5.0)
  ret i32 %r
}
define i32 @incoming_stack(i32 %a0, i32 %a1, i32 %a2, i32 %a3, i32 %a4, i32 %a5,
; CHECK-LABEL: incoming_stack:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t0, 0(sp)
; CHECK-NEXT: lw t1, 4(sp)
; CHECK-NEXT: sub a0, t1, t0
; CHECK-NEXT: jalr zero, ra, 0
                           i32 %a6, i32 %a7, i32 %s0, i32 %s1) {
  %r = sub i32 %s1, %s0
  ret i32 %r
}
define i32 @call_varargs(i32 %x) {
; CHECK-LABEL: call_varargs:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -32
; CHECK-NEXT: lui t0, 258048
; CHECK-NEXT: sw ra, 28(sp) # 4-byte Folded Spill
; CHECK-NEXT: sw t0, 4(sp)
; CHECK-NEXT: addi t0, zero, 7
; CHECK-NEXT: sw t0, 0(sp)
; CHECK-NEXT: jal ra, vcallee
; CHECK-NEXT: lw ra, 28(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 32
; CHECK-NEXT: jalr zero, ra, 0
  %r = call i32 (i32, ...) @vcallee(i32 %x, i32 7, float 0.5)
  ret i32 %r
}
define i32 @sum_varargs(i32 %n, ...) {
; CHECK-LABEL: sum_varargs:
; CHECK-NEXT: # %bb.0: # %entry
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi t1, sp, 16
; CHECK-NEXT: lw t0, 16(sp)
; CHECK-NEXT: ori t1, t1, 8
; CHECK-NEXT: sw t1, 12(sp)
; CHECK-NEXT: lw t1, 20(sp)
; CHECK-NEXT: add a0, t0, t1
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
entry:
  %ap = alloca ptr
  call void @llvm.va_start(ptr %ap)
  %a = va_arg ptr %ap, i32
  %b = va_arg ptr %ap, i32
  call void @llvm.va_end(ptr %ap)
  %s = add i32 %a, %b
  ret i32 %s
}
define i32 @indirect(ptr %f, i32 %x) {
; CHECK-LABEL: indirect:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi t0, a0, 0
; CHECK-NEXT: addi a0, a1, 0
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jalr ra, t0, 0
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %r = call i32 %f(i32 %x)
  ret i32 %r
}
define i32 @sret_call() {
; CHECK-LABEL: sret_call:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi a0, sp, 0
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, big_result
; CHECK-NEXT: lw a0, 8(sp)
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %r = call { i32, i32, i32 } @big_result()
  %a = extractvalue { i32, i32, i32 } %r, 2
  ret i32 %a
}
define { i32, i32, i32 } @sret_return(i32 %x) {
; CHECK-LABEL: sret_return:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sw a1, 8(a0)
; CHECK-NEXT: sw a1, 4(a0)
; CHECK-NEXT: sw a1, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %a = insertvalue { i32, i32, i32 } undef, i32 %x, 0
  %b = insertvalue { i32, i32, i32 } %a, i32 %x, 1
  %c = insertvalue { i32, i32, i32 } %b, i32 %x, 2
  ret { i32, i32, i32 } %c
}
declare void @llvm.va_start(ptr)
declare void @llvm.va_end(ptr)
