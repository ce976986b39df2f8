; binary32 arithmetic, min/max, sign operations, special functions and conversions.
; fma only with +fma; the approximate reciprocal family only with +approx and
; afn/arcp fast-math flags.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s
; RUN: %llc -verify-machineinstrs -mattr=+fma < %s | FileCheck %s --check-prefix=FMA
; RUN: %llc -verify-machineinstrs -mattr=+approx < %s | FileCheck %s --check-prefix=APPROX

define float @fadd(float %a, float %b) { %r = fadd float %a, %b
; APPROX-LABEL: fadd:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fadd t0, t0, t1
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fadd:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fadd t0, t0, t1
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fadd:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fadd t0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @fsub(float %a, float %b) { %r = fsub float %a, %b
; APPROX-LABEL: fsub:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fsub t0, t0, t1
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fsub:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fsub t0, t0, t1
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fsub:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fsub t0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @fmul(float %a, float %b) { %r = fmul float %a, %b
; APPROX-LABEL: fmul:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fmul t0, t0, t1
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fmul:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fmul t0, t0, t1
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fmul:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fmul t0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @fdiv(float %a, float %b) { %r = fdiv float %a, %b
; APPROX-LABEL: fdiv:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fdiv t0, t0, t1
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fdiv:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fdiv t0, t0, t1
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fdiv:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fdiv t0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @fdiv_fast(float %a, float %b) { %r = fdiv arcp float %a, %b
; APPROX-LABEL: fdiv_fast:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fdiva t0, t0, t1
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fdiv_fast:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fdiv t0, t0, t1
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fdiv_fast:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fdiv t0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @rcp(float %a) { %r = fdiv float 1.0, %a
; APPROX-LABEL: rcp:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: frcp t0, t0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: rcp:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: frcp t0, t0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: rcp:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: frcp t0, t0
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @rcp_fast(float %a) { %r = fdiv afn float 1.0, %a
; APPROX-LABEL: rcp_fast:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: frcpa t0, t0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: rcp_fast:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: frcp t0, t0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: rcp_fast:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: frcp t0, t0
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @rsqrt_fast(float %a) {
; APPROX-LABEL: rsqrt_fast:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: frsqrta t0, t0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: rsqrt_fast:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: frsqrt t0, t0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: rsqrt_fast:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: frsqrt t0, t0
; CHECK-NEXT: jalr zero, ra, 0
  %s = call afn float @llvm.sqrt.f32(float %a)
  %r = fdiv afn float 1.0, %s
  ret float %r
}
define float @rsqrt_exact(float %a) {
; APPROX-LABEL: rsqrt_exact:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fsqrt t0, t0
; APPROX-NEXT: frcp t0, t0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: rsqrt_exact:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fsqrt t0, t0
; FMA-NEXT: frcp t0, t0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: rsqrt_exact:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fsqrt t0, t0
; CHECK-NEXT: frcp t0, t0
; CHECK-NEXT: jalr zero, ra, 0
  %s = call float @llvm.sqrt.f32(float %a)
  %r = fdiv float 1.0, %s
  ret float %r
}
define float @sqrt(float %a) { %r = call float @llvm.sqrt.f32(float %a)
  ret float %r }
define float @min(float %a, float %b) { %r = call float @llvm.minnum.f32(float %a, float %b)
  ret float %r }
define float @max(float %a, float %b) { %r = call float @llvm.maxnum.f32(float %a, float %b)
  ret float %r }
define float @abs(float %a) { %r = call float @llvm.fabs.f32(float %a)
  ret float %r }
define float @neg(float %a) { %r = fneg float %a
; APPROX-LABEL: neg:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fneg t0, t0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: neg:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fneg t0, t0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: neg:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fneg t0, t0
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @copysign(float %a, float %b) { %r = call float @llvm.copysign.f32(float %a, float %b)
  ret float %r }
define float @muladd(float %a, float %b, float %c) {
; APPROX-LABEL: muladd:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fmul t0, t0, t1
; APPROX-NEXT: fadd t0, t0, t2
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: muladd:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fmadd t0, t0, t1, t2
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: muladd:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fmul t0, t0, t1
; CHECK-NEXT: fadd t0, t0, t2
; CHECK-NEXT: jalr zero, ra, 0
  %r = call float @llvm.fmuladd.f32(float %a, float %b, float %c)
  ret float %r
}
define float @fma_msub(float %a, float %b, float %c) {
; APPROX-LABEL: fma_msub:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: addi sp, sp, -16
; APPROX-NEXT: fneg t2, t2
; APPROX-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; APPROX-NEXT: jal ra, fmaf
; APPROX-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; APPROX-NEXT: addi sp, sp, 16
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fma_msub:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fmsub t0, t0, t1, t2
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fma_msub:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: fneg t2, t2
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, fmaf
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %n = fneg float %c
  %r = call float @llvm.fma.f32(float %a, float %b, float %n)
  ret float %r
}
define float @fma_nmadd(float %a, float %b, float %c) {
; APPROX-LABEL: fma_nmadd:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: addi sp, sp, -16
; APPROX-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; APPROX-NEXT: jal ra, fmaf
; APPROX-NEXT: fneg t0, t0
; APPROX-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; APPROX-NEXT: addi sp, sp, 16
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fma_nmadd:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fnmadd t0, t0, t1, t2
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fma_nmadd:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, fmaf
; CHECK-NEXT: fneg t0, t0
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %f = call float @llvm.fma.f32(float %a, float %b, float %c)
  %r = fneg float %f
  ret float %r
}
define float @fma_nmsub(float %a, float %b, float %c) {
; APPROX-LABEL: fma_nmsub:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: addi sp, sp, -16
; APPROX-NEXT: fneg t0, t0
; APPROX-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; APPROX-NEXT: jal ra, fmaf
; APPROX-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; APPROX-NEXT: addi sp, sp, 16
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fma_nmsub:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fnmsub t0, t0, t1, t2
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fma_nmsub:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: fneg t0, t0
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, fmaf
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %n = fneg float %a
  %r = call float @llvm.fma.f32(float %n, float %b, float %c)
  ret float %r
}
define i32 @fptosi(float %a) { %r = fptosi float %a to i32
; APPROX-LABEL: fptosi:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fcvt.w.s a0, t0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fptosi:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fcvt.w.s a0, t0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fptosi:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fcvt.w.s a0, t0
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define i32 @fptoui(float %a) { %r = fptoui float %a to i32
; APPROX-LABEL: fptoui:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fcvt.wu.s a0, t0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fptoui:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fcvt.wu.s a0, t0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fptoui:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fcvt.wu.s a0, t0
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define float @sitofp(i32 %a) { %r = sitofp i32 %a to float
; APPROX-LABEL: sitofp:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fcvt.s.w t0, a0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: sitofp:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fcvt.s.w t0, a0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: sitofp:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fcvt.s.w t0, a0
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define float @uitofp(i32 %a) { %r = uitofp i32 %a to float
; APPROX-LABEL: uitofp:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: fcvt.s.wu t0, a0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: uitofp:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: fcvt.s.wu t0, a0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: uitofp:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fcvt.s.wu t0, a0
; CHECK-NEXT: jalr zero, ra, 0
  ret float %r }
define i32 @bitcast(float %a) { %r = bitcast float %a to i32
; APPROX-LABEL: bitcast:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: addi a0, t0, 0
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: bitcast:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: addi a0, t0, 0
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: bitcast:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, t0, 0
; CHECK-NEXT: jalr zero, ra, 0
  ret i32 %r }
define double @fadd_f64(double %a, double %b) { %r = fadd double %a, %b
; APPROX-LABEL: fadd_f64:
; APPROX-NEXT: # %bb.0:
; APPROX-NEXT: addi sp, sp, -16
; APPROX-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; APPROX-NEXT: jal ra, __adddf3
; APPROX-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; APPROX-NEXT: addi sp, sp, 16
; APPROX-NEXT: jalr zero, ra, 0
; FMA-LABEL: fadd_f64:
; FMA-NEXT: # %bb.0:
; FMA-NEXT: addi sp, sp, -16
; FMA-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; FMA-NEXT: jal ra, __adddf3
; FMA-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; FMA-NEXT: addi sp, sp, 16
; FMA-NEXT: jalr zero, ra, 0
; CHECK-LABEL: fadd_f64:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, __adddf3
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  ret double %r }

declare float @llvm.sqrt.f32(float)
declare float @llvm.minnum.f32(float, float)
declare float @llvm.maxnum.f32(float, float)
declare float @llvm.fabs.f32(float)
declare float @llvm.copysign.f32(float, float)
declare float @llvm.fmuladd.f32(float, float, float)
declare float @llvm.fma.f32(float, float, float)
