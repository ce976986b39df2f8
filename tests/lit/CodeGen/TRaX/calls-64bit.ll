; 64-bit arguments (docs/isa.md "calling convention"): two consecutive registers, low word
; first, or two stack slots, the first 8-aligned; never a7 and a stack slot. When only a7
; is left the value goes on the stack whole and a7 stays unused, so every later argument
; follows on the stack. Variadic 64-bit values are 8-aligned on the stack too.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

declare void @seven_then_i64(i32, i32, i32, i32, i32, i32, i32, i64, i32)
declare void @six_then_i64(i32, i32, i32, i32, i32, i32, i64)
declare void @nine_then_double(i32, i32, i32, i32, i32, i32, i32, i32, i32, double)
declare void @variadic(i32, ...)

; 0x2_0000_0009 goes to sp+0 (low word 9) and sp+4 (high word 2); the last i32 to sp+8.
define void @call_straddle() {
; CHECK-LABEL: call_straddle:
; CHECK-NOT: a7
; CHECK-DAG: addi [[TEN:t[0-9]+]], zero, 10
; CHECK-DAG: sw [[TEN]], 8(sp)
; CHECK-DAG: addi [[HI:t[0-9]+]], zero, 2
; CHECK-DAG: sw [[HI]], 4(sp)
; CHECK-DAG: addi [[LO:t[0-9]+]], zero, 9
; CHECK-DAG: sw [[LO]], 0(sp)
; CHECK-NOT: a7
; CHECK: jal ra, seven_then_i64
  call void @seven_then_i64(i32 1, i32 2, i32 3, i32 4, i32 5, i32 6, i32 7,
                            i64 8589934601, i32 10)
  ret void
}

; The callee reads the halves from its incoming stack, and its 9th argument from sp+8.
define i32 @straddle_callee(i32 %a, i32 %b, i32 %c, i32 %d, i32 %e, i32 %f, i32 %g,
                            i64 %h, i32 %i) {
; CHECK-LABEL: straddle_callee:
; CHECK-DAG: lw [[HI:t[0-9]+]], 4(sp)
; CHECK-DAG: lw [[LO:t[0-9]+]], 0(sp)
; CHECK-DAG: lw [[I:t[0-9]+]], 8(sp)
; CHECK: add [[S:t[0-9]+]], [[LO]], [[HI]]
; CHECK: add [[T:t[0-9]+]], [[S]], [[I]]
; CHECK: add a0, [[T]], a6
; CHECK-NEXT: jalr zero, ra, 0
  %lo = trunc i64 %h to i32
  %s = lshr i64 %h, 32
  %hi = trunc i64 %s to i32
  %x = add i32 %lo, %hi
  %y = add i32 %x, %i
  %z = add i32 %y, %g
  ret i32 %z
}

; Two registers left: a6 (low) and a7 (high), no stack.
define void @call_pair() {
; CHECK-LABEL: call_pair:
; CHECK-DAG: addi a6, zero, 9
; CHECK-DAG: addi a7, zero, 2
; CHECK-NOT: sw {{[at][0-9]+}}, {{[0-9]+}}(sp)
; CHECK: jal ra, six_then_i64
  call void @six_then_i64(i32 1, i32 2, i32 3, i32 4, i32 5, i32 6, i64 8589934601)
  ret void
}

; No register left: the 9th i32 at sp+0, the double (1.0 = 0x3ff00000_00000000) 8-aligned
; at sp+8 / sp+12, nothing at sp+4.
define void @call_double_on_stack() {
; CHECK-LABEL: call_double_on_stack:
; CHECK-NOT: {{[^0-9]}}4(sp)
; CHECK-DAG: sw zero, 8(sp)
; CHECK-DAG: lui [[ONE:t[0-9]+]], 261888
; CHECK-DAG: sw [[ONE]], 12(sp)
; CHECK-DAG: sw {{t[0-9]+}}, 0(sp)
; CHECK-NOT: {{[^0-9]}}4(sp)
; CHECK: jal ra, nine_then_double
  call void @nine_then_double(i32 1, i32 2, i32 3, i32 4, i32 5, i32 6, i32 7, i32 8,
                              i32 9, double 1.0)
  ret void
}

; Variadic: the i32 at sp+0, the i64 8-aligned at sp+8 / sp+12.
define void @call_variadic() {
; CHECK-LABEL: call_variadic:
; CHECK-NOT: {{[^0-9]}}4(sp)
; CHECK-DAG: sw [[TWO:t[0-9]+]], 0(sp)
; CHECK-DAG: addi [[THREE:t[0-9]+]], zero, 3
; CHECK-DAG: sw [[THREE]], 8(sp)
; CHECK-DAG: sw zero, 12(sp)
; CHECK-NOT: {{[^0-9]}}4(sp)
; CHECK: jal ra, variadic
  call void (i32, ...) @variadic(i32 1, i32 2, i64 3)
  ret void
}
