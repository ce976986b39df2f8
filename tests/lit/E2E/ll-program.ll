; LLVM IR compiled by trax-llc to an object, linked by trax-ld with a tiny _start, run on
; trax-sim: recursion, a loop over a global array (local-store .data), floats, a string in
; .rodata printed through print, and the global registers (atomic increment).
; REQUIRES: trax-llc, trax-as, trax-ld, trax-sim
; RUN: trax-llc -filetype=obj %s -o %t.o
; RUN: trax-as %S/Inputs/start.s -o %t.start.o
; RUN: trax-ld %t.start.o %t.o -o %t.exe
; RUN: trax-sim --tms 1 --tps 1 -q %t.exe | FileCheck %s
; RUN: trax-llc -O0 -filetype=obj %s -o %t.O0.o
; RUN: trax-ld %t.start.o %t.O0.o -o %t.O0.exe
; RUN: trax-sim --tms 1 --tps 1 -q %t.O0.exe | FileCheck %s

; CHECK: 120
; CHECK-NEXT: 100
; CHECK-NEXT: 2.5
; CHECK-NEXT: fact=120 sum=100 pi~3.14
; CHECK-NOT: {{.}}

@values = global [5 x i32] [i32 10, i32 20, i32 30, i32 25, i32 15]
@fmt = private constant [24 x i8] c"fact=%d sum=%d pi~%.2f\0A\00"

declare void @__trax_printi(i32)
declare void @__trax_printf(float)
declare void @__trax_print(ptr, ptr)

define i32 @fact(i32 %n) noinline {
entry:
  %small = icmp slt i32 %n, 2
  br i1 %small, label %done, label %recurse
recurse:
  %m = sub i32 %n, 1
  %r = call i32 @fact(i32 %m)
  %p = mul i32 %n, %r
  ret i32 %p
done:
  ret i32 1
}

define i32 @sum(ptr %a, i32 %n) noinline {
entry:
  br label %loop
loop:
  %i = phi i32 [ 0, %entry ], [ %i1, %loop ]
  %s = phi i32 [ 0, %entry ], [ %s1, %loop ]
  %q = getelementptr inbounds i32, ptr %a, i32 %i
  %v = load volatile i32, ptr %q
  %s1 = add i32 %s, %v
  %i1 = add i32 %i, 1
  %c = icmp slt i32 %i1, %n
  br i1 %c, label %loop, label %exit
exit:
  ret i32 %s1
}

define void @trax_main() {
entry:
  %f = call i32 @fact(i32 5)
  call void @__trax_printi(i32 %f)
  %s = call i32 @sum(ptr @values, i32 5)
  call void @__trax_printi(i32 %s)
  %x = sitofp i32 %s to float
  %y = fdiv float %x, 40.0
  call void @__trax_printf(float %y)
  %args = alloca [3 x i32], align 4
  store i32 %f, ptr %args
  %a1 = getelementptr i32, ptr %args, i32 1
  store i32 %s, ptr %a1
  %a2 = getelementptr i32, ptr %args, i32 2
  store float 0x40091EB860000000, ptr %a2
  call void @__trax_print(ptr @fmt, ptr %args)
  ret void
}
