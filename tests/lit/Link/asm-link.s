# Objects from trax-as linked by trax-ld: branch, jal, %hi/%lo and data relocations are
# resolved to the final addresses (.text at 0x1000, data from 256), which trax-objdump shows
# on the executable; a branch that cannot reach its target is a located link error.
# REQUIRES: trax-as, trax-ld, trax-objdump
# RUN: split-file %s %t
# RUN: trax-as %t/a.s -o %t/a.o
# RUN: trax-as %t/b.s -o %t/b.o
# RUN: trax-ld %t/a.o %t/b.o -o %t/exe
# RUN: trax-objdump -d -t %t/exe | FileCheck %s

# CHECK: 00001000 g .text {{[0-9a-f]+}} _start
# CHECK-DAG: 00001010 g .text {{[0-9a-f]+}} helper
# CHECK-DAG: 00000100 g .data {{[0-9a-f]+}} counter
# CHECK: 00001000 <_start>:
# CHECK-NEXT: 1000: {{[0-9a-f]+}} jal ra, 0x1010 <helper>
# CHECK-NEXT: 1004: {{[0-9a-f]+}} lui a0, 0
# CHECK-NEXT: 1008: {{[0-9a-f]+}} lw a1, 256(a0)
# CHECK-NEXT: 100c: {{[0-9a-f]+}} halt
# CHECK: 00001010 <helper>:
# CHECK-NEXT: 1010: {{[0-9a-f]+}} beq a0, zero, 0x1000 <_start>
# CHECK-NEXT: 1014: {{[0-9a-f]+}} jalr zero, ra, 0

# The .data word holding &helper is 0x1010.
# RUN: llvm-objdump -s -j .data %t/exe | FileCheck %s --check-prefix=DATA
# DATA: 0100 07000000 10100000

# RUN: trax-as %t/far.s -o %t/far.o
# RUN: not trax-ld %t/a.o %t/b.o %t/far.o -o %t/bad 2>&1 | FileCheck %s --check-prefix=FAR
# FAR: trax-ld: error: {{.*}}far.o:(.text+0x9c40): relocation R_TRAX_BRANCH against 'helper' out of range: {{-?[0-9]+}} instructions is not in [-8192, 8191]

#--- a.s
  .text
  .globl _start
_start:
  call helper
  lui a0, %hi(counter)
  lw a1, %lo(counter)(a0)
  halt

#--- b.s
  .text
  .globl helper
helper:
  beq a0, zero, _start
  ret
  .data
  .globl counter
counter:
  .word 7
  .word helper

#--- far.s
  .text
  .globl far
far:
  .space 40000
  bne a0, zero, helper
