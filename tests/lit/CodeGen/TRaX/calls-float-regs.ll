; The calling convention's two argument classes (docs/isa.md): i32/pointers in a0..a7,
; f32 in t0..t7 (r12..r19), each class counting its own registers; the ninth of a class
; goes on the stack in argument order; f32 results in t0/t1, i32 in a0/a1; variadic
; floats stay on the stack.
; REQUIRES: trax-backend
; RUN: %llc -O2 -verify-machineinstrs < %s | FileCheck %s

; A float argument and an int result meet without a copy.
define i32 @count_below(float %x, i32 %n, float %limit) {
; CHECK-LABEL: count_below:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: flt t0, t0, t1
; CHECK-NEXT: sub t0, zero, t0
; CHECK-NEXT: and a0, t0, a0
; CHECK-NEXT: jalr zero, ra, 0
  %c = fcmp olt float %x, %limit
  %r = select i1 %c, i32 %n, i32 0
  ret i32 %r
}

; The ninth float and the ninth int come from the stack, in argument order.
define float @ninth_of_each(float %f1, float %f2, float %f3, float %f4, float %f5, float %f6, float %f7, float %f8, i32 %i1, i32 %i2, i32 %i3, i32 %i4, i32 %i5, i32 %i6, i32 %i7, i32 %i8, float %f9, i32 %i9) {
; CHECK-LABEL: ninth_of_each:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t1, 0(sp)
; CHECK-NEXT: lw t0, 4(sp)
; CHECK-NEXT: fadd t1, t7, t1
; CHECK-NEXT: fcvt.s.w t0, t0
; CHECK-NEXT: fadd t0, t1, t0
; CHECK-NEXT: fcvt.s.w t1, a7
; CHECK-NEXT: fadd t0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  %a = fadd float %f8, %f9
  %b = sitofp i32 %i9 to float
  %c = fadd float %a, %b
  %d = sitofp i32 %i8 to float
  %e = fadd float %c, %d
  ret float %e
}

declare float @callee18(float, float, float, float, float, float, float, float, i32, i32,
                        i32, i32, i32, i32, i32, i32, float, i32)

define float @call_ninth_of_each() {
; CHECK-LABEL: call_ninth_of_each:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -32
; CHECK-NEXT: addi t0, zero, 9
; CHECK-NEXT: sw ra, 28(sp) # 4-byte Folded Spill
; CHECK-NEXT: lui t8, 266496
; CHECK-NEXT: lui t1, 262144
; CHECK-NEXT: lui t2, 263168
; CHECK-NEXT: lui t3, 264192
; CHECK-NEXT: lui t4, 264704
; CHECK-NEXT: lui t5, 265216
; CHECK-NEXT: lui t6, 265728
; CHECK-NEXT: lui t7, 266240
; CHECK-NEXT: addi a0, zero, 1
; CHECK-NEXT: addi a1, zero, 2
; CHECK-NEXT: addi a2, zero, 3
; CHECK-NEXT: addi a3, zero, 4
; CHECK-NEXT: addi a4, zero, 5
; CHECK-NEXT: addi a5, zero, 6
; CHECK-NEXT: addi a6, zero, 7
; CHECK-NEXT: addi a7, zero, 8
; CHECK-NEXT: sw t0, 4(sp)
; CHECK-NEXT: lui t0, 260096
; CHECK-NEXT: sw t8, 0(sp)
; CHECK-NEXT: jal ra, callee18
; CHECK-NEXT: lw ra, 28(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 32
; CHECK-NEXT: jalr zero, ra, 0
  %r = call float @callee18(float 1.0, float 2.0, float 3.0, float 4.0, float 5.0,
                            float 6.0, float 7.0, float 8.0, i32 1, i32 2, i32 3, i32 4,
                            i32 5, i32 6, i32 7, i32 8, float 9.0, i32 9)
  ret float %r
}

; A float result is read from t0; an int argument after a float one is in a0.
declare float @scale(float, i32)

define i32 @float_result_bits(float %x) {
; CHECK-LABEL: float_result_bits:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi a0, zero, 3
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, scale
; CHECK-NEXT: addi a0, t0, 0
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %r = call float @scale(float %x, i32 3)
  %b = bitcast float %r to i32
  ret i32 %b
}

; A mixed pair is returned in t0 (float) and a0 (int).
define { float, i32 } @mixed_pair(float %x, i32 %n) {
; CHECK-LABEL: mixed_pair:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: jalr zero, ra, 0
  %p = insertvalue { float, i32 } undef, float %x, 0
  %q = insertvalue { float, i32 } %p, i32 %n, 1
  ret { float, i32 } %q
}

; A 64-bit integer between floats takes a0/a1; the floats t0 and t1.
define float @i64_between_floats(float %x, i64 %v, float %y) {
; CHECK-LABEL: i64_between_floats:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fadd t0, t0, t1
; CHECK-NEXT: fcvt.s.w t1, a0
; CHECK-NEXT: fadd t0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  %lo = trunc i64 %v to i32
  %f = sitofp i32 %lo to float
  %s = fadd float %x, %y
  %r = fadd float %s, %f
  ret float %r
}

; Variadic floats (promoted by C to double, here passed as f32 bits) stay on the stack.
declare i32 @vfloat(float, ...)

define i32 @call_vfloat(float %x) {
; CHECK-LABEL: call_vfloat:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -32
; CHECK-NEXT: addi t1, zero, 5
; CHECK-NEXT: sw ra, 28(sp) # 4-byte Folded Spill
; CHECK-NEXT: sw t1, 4(sp)
; CHECK-NEXT: lui t1, 262144
; CHECK-NEXT: sw t1, 0(sp)
; CHECK-NEXT: jal ra, vfloat
; CHECK-NEXT: lw ra, 28(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 32
; CHECK-NEXT: jalr zero, ra, 0
  %r = call i32 (float, ...) @vfloat(float %x, float 2.0, i32 5)
  ret i32 %r
}
