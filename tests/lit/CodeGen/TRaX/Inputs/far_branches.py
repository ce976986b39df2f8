#!/usr/bin/env python3
"""Writes an LLVM IR program whose branches span more than a conditional branch reaches.

  far_branches.py N > out.ll

@forward: `if (a != 0) { N volatile stores; printi(1) }; printi(2)`; the branch around the
stores skips N instructions. @backward: a two-iteration loop whose body is N stores, so its
back edge jumps N instructions up. trax_main runs both (a = 1 and a = 0) and prints 1 2 2 3 3.
"""
import sys

n = int(sys.argv[1])
stores = "".join("  store volatile i32 %d, ptr %%slot\n" % (i & 7) for i in range(n))
print(f"""target datalayout = "e-m:e-p:32:32-i64:64-n32-S128"
target triple = "trax-unknown-elf"

declare void @__trax_printi(i32)

define void @forward(i32 %a) noinline {{
entry:
  %slot = alloca i32
  %c = icmp eq i32 %a, 0
  br i1 %c, label %exit, label %big
big:
{stores}  call void @__trax_printi(i32 1)
  br label %exit
exit:
  call void @__trax_printi(i32 2)
  ret void
}}

define void @backward(i32 %n) noinline {{
entry:
  %slot = alloca i32
  br label %loop
loop:
  %i = phi i32 [ 0, %entry ], [ %i.next, %loop ]
{stores}  %i.next = add i32 %i, 1
  %more = icmp slt i32 %i.next, %n
  br i1 %more, label %loop, label %done
done:
  call void @__trax_printi(i32 %i.next)
  ret void
}}

define i32 @trax_main() {{
  call void @forward(i32 1)
  call void @forward(i32 0)
  call void @backward(i32 3)
  call void @backward(i32 3)
  ret i32 0
}}""")
