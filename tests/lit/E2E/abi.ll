; Calls, frames and division linked and run on trax-sim, each checked by its printed result:
; variadic functions (i32, float and an 8-aligned i64 through va_arg), many values live
; across calls (callee-saved registers, spills), a frame larger than the 14-bit offset
; reaches, a variable-sized frame (frame pointer), recursion, and div/rem/divu/remu with
; negative operands. Independent of the argument registers: only results are checked.
; REQUIRES: trax-llc, trax-as, trax-ld, trax-sim
; RUN: trax-llc -filetype=obj %s -o %t.o
; RUN: trax-as %S/Inputs/start.s -o %t.start.o
; RUN: trax-ld %t.start.o %t.o -o %t.exe
; RUN: trax-sim --tms 1 --tps 1 -q %t.exe | FileCheck %s
; RUN: trax-llc -O0 -filetype=obj %s -o %t.O0.o
; RUN: trax-ld %t.start.o %t.O0.o -o %t.O0.exe
; RUN: trax-sim --tms 1 --tps 1 -q %t.O0.exe | FileCheck %s

; vsum(5, 1, 2, 3, 4, 5)
; CHECK: 15
; vmix(7, 2.5, 2^40 + 9, -3): 7 + 2 + (256 + 9: its two words) - 3
; CHECK-NEXT: 271
; 24 values live across calls: sum of (k + 1) * 11 for k < 24
; CHECK-NEXT: 3300
; 6000-word frame: a[4999] through a callee, a[5500] and a[17] directly
; CHECK-NEXT: 14997
; CHECK-NEXT: 16500
; CHECK-NEXT: 51
; variable-sized frame of 37 words: the sum of 0..36
; CHECK-NEXT: 666
; fib(15)
; CHECK-NEXT: 610
; -7 / 2, -7 % 2, 7 / -2, 7 % -2, 0xfffffff9 /u 2, 0xfffffff9 %u 2, 100 / 7
; CHECK-NEXT: -3
; CHECK-NEXT: -1
; CHECK-NEXT: -3
; CHECK-NEXT: 1
; CHECK-NEXT: 2147483644
; CHECK-NEXT: 1
; CHECK-NEXT: 14
; CHECK-NOT: {{.}}

declare void @__trax_printi(i32)
declare void @llvm.va_start(ptr)
declare void @llvm.va_end(ptr)

; Inputs the code generator cannot fold.
@inputs = global [8 x i32] [i32 -7, i32 2, i32 7, i32 -2, i32 -7, i32 37, i32 100, i32 15]

define i32 @vsum(i32 %n, ...) noinline {
entry:
  %ap = alloca ptr
  call void @llvm.va_start(ptr %ap)
  br label %loop
loop:
  %i = phi i32 [ 0, %entry ], [ %i1, %loop ]
  %s = phi i32 [ 0, %entry ], [ %s1, %loop ]
  %v = va_arg ptr %ap, i32
  %s1 = add i32 %s, %v
  %i1 = add i32 %i, 1
  %c = icmp slt i32 %i1, %n
  br i1 %c, label %loop, label %done
done:
  call void @llvm.va_end(ptr %ap)
  ret i32 %s1
}

define i32 @vmix(i32 %a, ...) noinline {
  %ap = alloca ptr
  call void @llvm.va_start(ptr %ap)
  %f = va_arg ptr %ap, float
  %l = va_arg ptr %ap, i64
  %b = va_arg ptr %ap, i32
  call void @llvm.va_end(ptr %ap)
  %fi = fptosi float %f to i32
  %lh = lshr i64 %l, 32
  %hi = trunc i64 %lh to i32
  %lo = trunc i64 %l to i32
  %li = add i32 %hi, %lo
  %s1 = add i32 %a, %fi
  %s2 = add i32 %s1, %li
  %s3 = add i32 %s2, %b
  ret i32 %s3
}

define i32 @id(i32 %x) noinline {
  ret i32 %x
}

; 24 values computed before calls and used after them.
define i32 @live_across(i32 %base) noinline {
entry:
  br label %make
make:
  %k = phi i32 [ 0, %entry ], [ %k1, %make ]
  %k1 = add i32 %k, 1
  %more = icmp slt i32 %k1, 1
  br i1 %more, label %make, label %body
body:
  %v0 = mul i32 %base, 1
  %v1 = mul i32 %base, 2
  %v2 = mul i32 %base, 3
  %v3 = mul i32 %base, 4
  %v4 = mul i32 %base, 5
  %v5 = mul i32 %base, 6
  %v6 = mul i32 %base, 7
  %v7 = mul i32 %base, 8
  %v8 = mul i32 %base, 9
  %v9 = mul i32 %base, 10
  %v10 = mul i32 %base, 11
  %v11 = mul i32 %base, 12
  %v12 = mul i32 %base, 13
  %v13 = mul i32 %base, 14
  %v14 = mul i32 %base, 15
  %v15 = mul i32 %base, 16
  %v16 = mul i32 %base, 17
  %v17 = mul i32 %base, 18
  %v18 = mul i32 %base, 19
  %v19 = mul i32 %base, 20
  %v20 = mul i32 %base, 21
  %v21 = mul i32 %base, 22
  %v22 = mul i32 %base, 23
  %v23 = mul i32 %base, 24
  %x = call i32 @id(i32 %v0)
  %y = call i32 @id(i32 %v23)
  %s0 = add i32 %x, %v1
  %s1 = add i32 %s0, %v2
  %s2 = add i32 %s1, %v3
  %s3 = add i32 %s2, %v4
  %s4 = add i32 %s3, %v5
  %s5 = add i32 %s4, %v6
  %s6 = add i32 %s5, %v7
  %s7 = add i32 %s6, %v8
  %s8 = add i32 %s7, %v9
  %s9 = add i32 %s8, %v10
  %s10 = add i32 %s9, %v11
  %s11 = add i32 %s10, %v12
  %s12 = add i32 %s11, %v13
  %s13 = add i32 %s12, %v14
  %s14 = add i32 %s13, %v15
  %s15 = add i32 %s14, %v16
  %s16 = add i32 %s15, %v17
  %s17 = add i32 %s16, %v18
  %s18 = add i32 %s17, %v19
  %s19 = add i32 %s18, %v20
  %s20 = add i32 %s19, %v21
  %s21 = add i32 %s20, %v22
  %s22 = add i32 %s21, %y
  ret i32 %s22
}

define i32 @load_at(ptr %a, i32 %i) noinline {
  %p = getelementptr inbounds i32, ptr %a, i32 %i
  %v = load i32, ptr %p
  ret i32 %v
}

; a[i] = 3 i in a 24000-byte frame
define void @big_frame() noinline {
entry:
  %a = alloca [6000 x i32], align 4
  br label %fill
fill:
  %i = phi i32 [ 0, %entry ], [ %i1, %fill ]
  %p = getelementptr inbounds [6000 x i32], ptr %a, i32 0, i32 %i
  %v = mul i32 %i, 3
  store i32 %v, ptr %p
  %i1 = add i32 %i, 1
  %c = icmp slt i32 %i1, 6000
  br i1 %c, label %fill, label %use
use:
  %x = call i32 @load_at(ptr %a, i32 4999)
  call void @__trax_printi(i32 %x)
  %q = getelementptr inbounds [6000 x i32], ptr %a, i32 0, i32 5500
  %y = load i32, ptr %q
  call void @__trax_printi(i32 %y)
  %r = getelementptr inbounds [6000 x i32], ptr %a, i32 0, i32 17
  %z = load i32, ptr %r
  call void @__trax_printi(i32 %z)
  ret void
}

define i32 @dynamic(i32 %n) noinline {
entry:
  %a = alloca i32, i32 %n, align 4
  br label %fill
fill:
  %i = phi i32 [ 0, %entry ], [ %i1, %fill ]
  %p = getelementptr inbounds i32, ptr %a, i32 %i
  store i32 %i, ptr %p
  %i1 = add i32 %i, 1
  %c = icmp slt i32 %i1, %n
  br i1 %c, label %fill, label %sum
sum:
  %j = phi i32 [ 0, %fill ], [ %j1, %sum ]
  %s = phi i32 [ 0, %fill ], [ %s1, %sum ]
  %q = getelementptr inbounds i32, ptr %a, i32 %j
  %v = call i32 @load_at(ptr %a, i32 %j)
  %s1 = add i32 %s, %v
  %j1 = add i32 %j, 1
  %d = icmp slt i32 %j1, %n
  br i1 %d, label %sum, label %done
done:
  ret i32 %s1
}

define i32 @fib(i32 %n) noinline {
  %small = icmp slt i32 %n, 2
  br i1 %small, label %base, label %rec
base:
  ret i32 %n
rec:
  %a = sub i32 %n, 1
  %b = sub i32 %n, 2
  %fa = call i32 @fib(i32 %a)
  %fb = call i32 @fib(i32 %b)
  %r = add i32 %fa, %fb
  ret i32 %r
}

define void @trax_main() {
  %s = call i32 (i32, ...) @vsum(i32 5, i32 1, i32 2, i32 3, i32 4, i32 5)
  call void @__trax_printi(i32 %s)
  %m = call i32 (i32, ...) @vmix(i32 7, float 2.5, i64 1099511627785, i32 -3)
  call void @__trax_printi(i32 %m)
  %l = call i32 @live_across(i32 11)
  call void @__trax_printi(i32 %l)
  call void @big_frame()
  %n = load i32, ptr getelementptr ([8 x i32], ptr @inputs, i32 0, i32 5)
  %d = call i32 @dynamic(i32 %n)
  call void @__trax_printi(i32 %d)
  %fn = load i32, ptr getelementptr ([8 x i32], ptr @inputs, i32 0, i32 7)
  %f = call i32 @fib(i32 %fn)
  call void @__trax_printi(i32 %f)
  %x0 = load i32, ptr @inputs
  %x1 = load i32, ptr getelementptr ([8 x i32], ptr @inputs, i32 0, i32 1)
  %x2 = load i32, ptr getelementptr ([8 x i32], ptr @inputs, i32 0, i32 2)
  %x3 = load i32, ptr getelementptr ([8 x i32], ptr @inputs, i32 0, i32 3)
  %x4 = load i32, ptr getelementptr ([8 x i32], ptr @inputs, i32 0, i32 4)
  %x6 = load i32, ptr getelementptr ([8 x i32], ptr @inputs, i32 0, i32 6)
  %q0 = sdiv i32 %x0, %x1
  call void @__trax_printi(i32 %q0)
  %r0 = srem i32 %x0, %x1
  call void @__trax_printi(i32 %r0)
  %q1 = sdiv i32 %x2, %x3
  call void @__trax_printi(i32 %q1)
  %r1 = srem i32 %x2, %x3
  call void @__trax_printi(i32 %r1)
  %q2 = udiv i32 %x4, %x1
  call void @__trax_printi(i32 %q2)
  %r2 = urem i32 %x4, %x1
  call void @__trax_printi(i32 %r2)
  %q3 = sdiv i32 %x6, 7
  call void @__trax_printi(i32 %q3)
  ret void
}
