; The calling convention at run time (docs/isa.md): a caller and a callee compiled
; separately agree on 9 floats and 9 ints interleaved (eight of each class in t0..t7 and
; a0..a7, the ninth of each on the stack in argument order), a float result in t0 and an
; int result in a0, and a variadic call whose floats go on the stack. -O2 and -O0.
; REQUIRES: trax-llc, trax-as, trax-ld, trax-sim
; RUN: split-file %s %t
; RUN: trax-as %S/Inputs/start.s -o %t/start.o
; RUN: trax-llc -O2 -filetype=obj %t/callee.ll -o %t/callee.o
; RUN: trax-llc -O2 -filetype=obj %t/caller.ll -o %t/caller.o
; RUN: trax-ld %t/start.o %t/caller.o %t/callee.o -o %t/exe
; RUN: trax-sim --tms 1 --tps 1 -q %t/exe | FileCheck %s
; RUN: trax-llc -O0 -filetype=obj %t/callee.ll -o %t/callee0.o
; RUN: trax-ld %t/start.o %t/caller.o %t/callee0.o -o %t/exe0
; RUN: trax-sim --tms 1 --tps 1 -q %t/exe0 | FileCheck %s

; weigh: f1 + 2 f2 + ... + 9 f9 with f_k = k/2, plus i1 + ... + i9 with i_k = 10 k.
; CHECK: 142.5
; CHECK-NEXT: 450
; count_below: 7 of the 8 values are below 3.75 (0.5 .. 3.5; not 4.0).
; CHECK-NEXT: 7
; vsum: 1.5 + 2.5 + 4 (the variadic ones, read from the stack).
; CHECK-NEXT: 8
; CHECK-NOT: {{.}}

;--- callee.ll
target datalayout = "e-m:e-p:32:32-i64:64-n32-S128"
target triple = "trax-unknown-elf"

define float @weigh(float %f1, i32 %i1, float %f2, i32 %i2, float %f3, i32 %i3, float %f4, i32 %i4, float %f5, i32 %i5, float %f6, i32 %i6, float %f7, i32 %i7, float %f8, i32 %i8, float %f9, i32 %i9, ptr %isum) noinline {
  %w2 = fmul float %f2, 2.0
  %w3 = fmul float %f3, 3.0
  %w4 = fmul float %f4, 4.0
  %w5 = fmul float %f5, 5.0
  %w6 = fmul float %f6, 6.0
  %w7 = fmul float %f7, 7.0
  %w8 = fmul float %f8, 8.0
  %w9 = fmul float %f9, 9.0
  %s2 = fadd float %f1, %w2
  %s3 = fadd float %s2, %w3
  %s4 = fadd float %s3, %w4
  %s5 = fadd float %s4, %w5
  %s6 = fadd float %s5, %w6
  %s7 = fadd float %s6, %w7
  %s8 = fadd float %s7, %w8
  %s9 = fadd float %s8, %w9
  %j2 = add i32 %i1, %i2
  %j3 = add i32 %j2, %i3
  %j4 = add i32 %j3, %i4
  %j5 = add i32 %j4, %i5
  %j6 = add i32 %j5, %i6
  %j7 = add i32 %j6, %i7
  %j8 = add i32 %j7, %i8
  %j9 = add i32 %j8, %i9
  store i32 %j9, ptr %isum
  ret float %s9
}

define i32 @count_below(float %limit, float %f1, float %f2, float %f3, float %f4, float %f5, float %f6, float %f7, float %f8) noinline {
  %c1 = fcmp olt float %f1, %limit
  %c2 = fcmp olt float %f2, %limit
  %c3 = fcmp olt float %f3, %limit
  %c4 = fcmp olt float %f4, %limit
  %c5 = fcmp olt float %f5, %limit
  %c6 = fcmp olt float %f6, %limit
  %c7 = fcmp olt float %f7, %limit
  %c8 = fcmp olt float %f8, %limit
  %n1 = zext i1 %c1 to i32
  %n2 = zext i1 %c2 to i32
  %n3 = zext i1 %c3 to i32
  %n4 = zext i1 %c4 to i32
  %n5 = zext i1 %c5 to i32
  %n6 = zext i1 %c6 to i32
  %n7 = zext i1 %c7 to i32
  %n8 = zext i1 %c8 to i32
  %a = add i32 %n1, %n2
  %b = add i32 %a, %n3
  %c = add i32 %b, %n4
  %d = add i32 %c, %n5
  %e = add i32 %d, %n6
  %f = add i32 %e, %n7
  %g = add i32 %f, %n8
  ret i32 %g
}

; vsum(n, ...): the sum of n variadic floats (passed as f32 words on the stack).
define float @vsum(i32 %n, ...) noinline {
entry:
  %ap = alloca ptr
  call void @llvm.va_start(ptr %ap)
  br label %loop
loop:
  %k = phi i32 [ 0, %entry ], [ %k1, %loop ]
  %acc = phi float [ 0.0, %entry ], [ %acc1, %loop ]
  %v = va_arg ptr %ap, float
  %acc1 = fadd float %acc, %v
  %k1 = add i32 %k, 1
  %more = icmp slt i32 %k1, %n
  br i1 %more, label %loop, label %done
done:
  call void @llvm.va_end(ptr %ap)
  ret float %acc1
}

declare void @llvm.va_start(ptr)
declare void @llvm.va_end(ptr)

;--- caller.ll
target datalayout = "e-m:e-p:32:32-i64:64-n32-S128"
target triple = "trax-unknown-elf"

declare float @weigh(float, i32, float, i32, float, i32, float, i32, float, i32, float, i32, float, i32, float, i32, float, i32, ptr)
declare i32 @count_below(float, float, float, float, float, float, float, float, float)
declare float @vsum(i32, ...)
declare void @__trax_printi(i32)
declare void @__trax_printf(float)

define i32 @trax_main() {
  %isum = alloca i32
  %w = call float @weigh(float 0.5, i32 10, float 1.0, i32 20, float 1.5, i32 30, float 2.0, i32 40, float 2.5, i32 50, float 3.0, i32 60, float 3.5, i32 70, float 4.0, i32 80, float 4.5, i32 90, ptr %isum)
  call void @__trax_printf(float %w)
  %i = load i32, ptr %isum
  call void @__trax_printi(i32 %i)
  %n = call i32 @count_below(float 3.75, float 0.5, float 1.0, float 1.5, float 2.0, float 2.5, float 3.0, float 3.5, float 4.0)
  call void @__trax_printi(i32 %n)
  %v = call float (i32, ...) @vsum(i32 3, float 1.5, float 2.5, float 4.0)
  call void @__trax_printf(float %v)
  ret i32 0
}
