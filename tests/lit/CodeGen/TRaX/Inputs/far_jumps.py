#!/usr/bin/env python3
"""Writes an LLVM IR program whose jumps span more than jal reaches (+-512K instructions).

  far_jumps.py [--all-registers-live] > out.ll

@skip(a): `if (a == 0) { 2.5 MiB of code }; print a, a + 1, a (a + 1), that ^ 5` (too
much to duplicate into both paths). The branch around the block
becomes the inverted branch over a far jump: lui/addi of the target's address into a
register, then jalr. The block is inline assembly `.space` (zero words, which would
fault if run: trax_main only takes the jump), so llc has little to do.
With --all-registers-live every allocatable register holds a value across the jump
(inline assembly defines them before and uses them after), so the jump's register has
to be spilled to the function's emergency slot and reloaded at the target; trax_main
prints one of those values after the jump to show it survived.
"""
import sys

all_live = "--all-registers-live" in sys.argv[1:]
space = 2621440  # 2.5 MiB: past jal's 2 MiB

# Allocatable registers (compiler/backend/TRaXRegisterInfo.td): all but zero, ra, sp, and
# a0 (the argument, live anyway).
regs = [3] + list(range(5, 64)) if all_live else []
defs = "".join(
    f'  %v{r} = call i32 asm sideeffect "addi r{r}, zero, {r}", "={{r{r}}}"()\n' for r in regs)
uses = "".join(f'  call void asm sideeffect "# use r{r}", "{{r{r}}}"(i32 %v{r})\n' for r in regs)
show = '  call void asm sideeffect "printi r63", "{r63}"(i32 %v63)\n' if all_live else ""

print(f"""target datalayout = "e-m:e-p:32:32-i64:64-n32-S128"
target triple = "trax-unknown-elf"

declare void @__trax_printi(i32)

; First, so that its call to @skip (jal) is near.
define i32 @trax_main() {{
  call void @skip(i32 7)
  ret i32 0
}}

define void @skip(i32 %a) noinline {{
entry:
{defs}  %c = icmp eq i32 %a, 0
  br i1 %c, label %big, label %exit
big:
  call void asm sideeffect ".space {space}", ""()
  br label %exit
exit:
{uses}{show}  %b = add i32 %a, 1
  %d = mul i32 %a, %b
  %e = xor i32 %d, 5
  call void @__trax_printi(i32 %a)
  call void @__trax_printi(i32 %b)
  call void @__trax_printi(i32 %d)
  call void @__trax_printi(i32 %e)
  ret void
}}""")
