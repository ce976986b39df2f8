; memcpy, memmove and memset as the backend emits them, linked and run: small ones inline,
; large, unaligned or overlapping ones calls into the runtime (runtime/lib/memory.cpp, here
; compiled from libtrax_rt.bc by trax-llc and linked by trax-ld). Every result is printed.
; REQUIRES: trax-llc, trax-ld, trax-sim, trax-runtime
; RUN: trax-llc -filetype=obj %s -o %t.o
; RUN: trax-llc -filetype=obj %trax_lib/trax/libtrax_rt.bc -o %t.rt.o
; RUN: trax-ld %t.rt.o %t.o -o %t.exe
; RUN: trax-objdump -d %t.exe | FileCheck %s --check-prefix=CALLS
; RUN: trax-sim --tms 1 --tps 1 -q %t.exe | FileCheck %s

; The large ones really are calls (the small ones are not).
; CALLS-LABEL: <trax_main>:
; CALLS-DAG: jal ra, {{.*}} <memcpy>
; CALLS-DAG: jal ra, {{.*}} <memmove>
; CALLS-DAG: jal ra, {{.*}} <memset>

; memcpy of 400 bytes: the weighted sum of b = a (a[i] = 7i + 1).
; CHECK: 2338150
; memmove one word up, overlapping (the runtime copies backwards): a[0], a[1], a[2], a[99].
; CHECK-NEXT: 1
; CHECK-NEXT: 1
; CHECK-NEXT: 8
; CHECK-NEXT: 687
; memset of 256 bytes with 0x5a: b[0], b[63], then b[64] untouched (7 * 64 + 1).
; CHECK-NEXT: 1515870810
; CHECK-NEXT: 1515870810
; CHECK-NEXT: 449
; memcpy of 9 bytes to an odd address (byte copies in the runtime): b[0..3] hold
; 5a | 01 00 00 00 08 00 00 00 0f | 5a 5a 5a 5a 5a 5a.
; CHECK-NEXT: 346
; CHECK-NEXT: 2048
; CHECK-NEXT: 1515851520
; CHECK-NEXT: 1515870810
; small inline memcpy (16 bytes) and memset (8 bytes): b[4..7] = a[0..3], b[8], b[9].
; CHECK-NEXT: 1
; CHECK-NEXT: 8
; CHECK-NEXT: 15
; CHECK-NEXT: 22
; CHECK-NEXT: -1
; CHECK-NEXT: -1
; CHECK-NOT: {{.}}

declare void @__trax_printi(i32)
declare void @llvm.memcpy.p0.p0.i32(ptr, ptr, i32, i1)
declare void @llvm.memmove.p0.p0.i32(ptr, ptr, i32, i1)
declare void @llvm.memset.p0.i32(ptr, i8, i32, i1)

; sum of (i + 1) * v[i]
define i32 @weighted(ptr %v, i32 %n) noinline {
entry:
  br label %loop
loop:
  %i = phi i32 [ 0, %entry ], [ %i1, %loop ]
  %s = phi i32 [ 0, %entry ], [ %s1, %loop ]
  %q = getelementptr inbounds i32, ptr %v, i32 %i
  %x = load i32, ptr %q
  %i1 = add i32 %i, 1
  %w = mul i32 %x, %i1
  %s1 = add i32 %s, %w
  %c = icmp slt i32 %i1, %n
  br i1 %c, label %loop, label %exit
exit:
  ret i32 %s1
}

define void @print_at(ptr %v, i32 %i) noinline {
  %q = getelementptr inbounds i32, ptr %v, i32 %i
  %x = load i32, ptr %q
  call void @__trax_printi(i32 %x)
  ret void
}

define void @trax_main() {
entry:
  %a = alloca [100 x i32], align 4
  %b = alloca [100 x i32], align 4
  br label %fill
fill:
  %i = phi i32 [ 0, %entry ], [ %i1, %fill ]
  %q = getelementptr inbounds i32, ptr %a, i32 %i
  %m = mul i32 %i, 7
  %v = add i32 %m, 1
  store i32 %v, ptr %q
  %i1 = add i32 %i, 1
  %c = icmp slt i32 %i1, 100
  br i1 %c, label %fill, label %copy
copy:
  call void @llvm.memcpy.p0.p0.i32(ptr align 4 %b, ptr align 4 %a, i32 400, i1 false)
  %sum = call i32 @weighted(ptr %b, i32 100)
  call void @__trax_printi(i32 %sum)

  %a1 = getelementptr inbounds i32, ptr %a, i32 1
  call void @llvm.memmove.p0.p0.i32(ptr align 4 %a1, ptr align 4 %a, i32 396, i1 false)
  call void @print_at(ptr %a, i32 0)
  call void @print_at(ptr %a, i32 1)
  call void @print_at(ptr %a, i32 2)
  call void @print_at(ptr %a, i32 99)

  call void @llvm.memset.p0.i32(ptr align 4 %b, i8 90, i32 256, i1 false)
  call void @print_at(ptr %b, i32 0)
  call void @print_at(ptr %b, i32 63)
  call void @print_at(ptr %b, i32 64)

  ; bytes 1..9 of b = the first 9 bytes of the original a (now a[1..], as a[0] = a[1] = 1)
  %b1 = getelementptr inbounds i8, ptr %b, i32 1
  call void @llvm.memcpy.p0.p0.i32(ptr align 1 %b1, ptr align 4 %a1, i32 9, i1 false)
  call void @print_at(ptr %b, i32 0)
  call void @print_at(ptr %b, i32 1)
  call void @print_at(ptr %b, i32 2)
  call void @print_at(ptr %b, i32 3)

  %b4 = getelementptr inbounds i32, ptr %b, i32 4
  call void @llvm.memcpy.p0.p0.i32(ptr align 4 %b4, ptr align 4 %a1, i32 16, i1 false)
  %b8 = getelementptr inbounds i32, ptr %b, i32 8
  call void @llvm.memset.p0.i32(ptr align 4 %b8, i8 -1, i32 8, i1 false)
  call void @print_at(ptr %b, i32 4)
  call void @print_at(ptr %b, i32 5)
  call void @print_at(ptr %b, i32 6)
  call void @print_at(ptr %b, i32 7)
  call void @print_at(ptr %b, i32 8)
  call void @print_at(ptr %b, i32 9)
  ret void
}
