; Constant materialisation at the edges of each form (constants.ll has the typical cases):
; i32 values at and past the ends of the 14-bit immediate, lui alone, low parts 0xfff and
; 0xffe under a negative high part, the ends of the range; f32 infinities, NaN, FLT_MAX,
; FLT_MIN, subnormals (whose bit patterns fit one addi) and a lui-only value.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

define i32 @imm14_past_max() { ret i32 8192 }
; CHECK-LABEL: imm14_past_max:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui a0, 2
; CHECK-NEXT: jalr zero, ra, 0
define i32 @imm14_past_min() { ret i32 -8193 }
; CHECK-LABEL: imm14_past_min:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 1048573
; CHECK-NEXT: addi a0, t0, 4095
; CHECK-NEXT: jalr zero, ra, 0
define i32 @minus_one() { ret i32 -1 }
; CHECK-LABEL: minus_one:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, zero, -1
; CHECK-NEXT: jalr zero, ra, 0
define i32 @low_part_zero() { ret i32 65536 }
; CHECK-LABEL: low_part_zero:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui a0, 16
; CHECK-NEXT: jalr zero, ra, 0
define i32 @low_part_fff() { ret i32 1048575 }
; CHECK-LABEL: low_part_fff:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 255
; CHECK-NEXT: addi a0, t0, 4095
; CHECK-NEXT: jalr zero, ra, 0
define i32 @int_max() { ret i32 2147483647 }
; CHECK-LABEL: int_max:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 524287
; CHECK-NEXT: addi a0, t0, 4095
; CHECK-NEXT: jalr zero, ra, 0
define i32 @all_but_low_bits() { ret i32 -4096 }
; CHECK-LABEL: all_but_low_bits:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, zero, -4096
; CHECK-NEXT: jalr zero, ra, 0
define i32 @neg_low_part_fff() { ret i32 -8194 }
; CHECK-LABEL: neg_low_part_fff:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 1048573
; CHECK-NEXT: addi a0, t0, 4094
; CHECK-NEXT: jalr zero, ra, 0

; f32 constants are materialised as their bit patterns whatever the value (here as an
; operand of fadd, so the value is a floating-point constant of the DAG, not folded into
; an integer store).
define void @f32_edges(ptr %p) {
; CHECK-LABEL: f32_edges:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t0, 0(a0)
; CHECK-NEXT: lui t1, 522240
; CHECK-NEXT: lui t2, 1046528
; CHECK-NEXT: fadd t1, t0, t1
; CHECK-NEXT: fadd t2, t0, t2
; CHECK-NEXT: sw t1, 0(a0)
; CHECK-NEXT: lui t1, 523264
; CHECK-NEXT: sw t2, 0(a0)
; CHECK-NEXT: lui t2, 522239
; CHECK-NEXT: addi t2, t2, 4095
; CHECK-NEXT: fadd t1, t0, t1
; CHECK-NEXT: fadd t2, t0, t2
; CHECK-NEXT: sw t1, 0(a0)
; CHECK-NEXT: lui t1, 2048
; CHECK-NEXT: sw t2, 0(a0)
; CHECK-NEXT: addi t2, zero, 1
; CHECK-NEXT: fadd t1, t0, t1
; CHECK-NEXT: fadd t2, t0, t2
; CHECK-NEXT: sw t1, 0(a0)
; CHECK-NEXT: lui t1, 524288
; CHECK-NEXT: addi t1, t1, 1
; CHECK-NEXT: sw t2, 0(a0)
; CHECK-NEXT: lui t2, 258048
; CHECK-NEXT: fadd t1, t0, t1
; CHECK-NEXT: fadd t0, t0, t2
; CHECK-NEXT: sw t1, 0(a0)
; CHECK-NEXT: sw t0, 0(a0)
; CHECK-NEXT: jalr zero, ra, 0
  %x = load float, ptr %p
  %a = fadd float %x, 0x7FF0000000000000 ; +inf: 0x7f800000
  store volatile float %a, ptr %p
  %b = fadd float %x, 0xFFF0000000000000 ; -inf: 0xff800000
  store volatile float %b, ptr %p
  %c = fadd float %x, 0x7FF8000000000000 ; quiet NaN: 0x7fc00000
  store volatile float %c, ptr %p
  %d = fadd float %x, 0x47EFFFFFE0000000 ; FLT_MAX: 0x7f7fffff
  store volatile float %d, ptr %p
  %e = fadd float %x, 0x3810000000000000 ; FLT_MIN: 0x00800000
  store volatile float %e, ptr %p
  %f = fadd float %x, 0x36A0000000000000 ; smallest subnormal: 0x00000001
  store volatile float %f, ptr %p
  %g = fadd float %x, 0xB6A0000000000000 ; its negative: 0x80000001
  store volatile float %g, ptr %p
  %h = fadd float %x, 0.5 ; 0x3f000000: lui alone
  store volatile float %h, ptr %p
  ret void
}
