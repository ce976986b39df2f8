# An assembly program, assembled, linked and run: the start-up code calls trax_main and
# halts; trax_main computes with data in the local store image (.data, .rodata, .bss via
# %hi/%lo), calls a function in another object, loops, and prints through printi/print.
# REQUIRES: trax-as, trax-ld, trax-sim
# RUN: split-file %s %t
# RUN: trax-as %t/start.s -o %t/start.o
# RUN: trax-as %t/main.s -o %t/main.o
# RUN: trax-as %t/lib.s -o %t/lib.o
# RUN: trax-ld %t/start.o %t/main.o %t/lib.o -o %t/prog
# RUN: trax-sim --tms 1 --tps 1 -q %t/prog | FileCheck %s
# Two threads print in thread order.
# RUN: trax-sim --tms 1 --tps 2 -q %t/prog | FileCheck %s --check-prefix=TWO

# CHECK: 55
# CHECK-NEXT: 42
# CHECK-NEXT: sum=55 answer=42 id=0
# CHECK-NOT: {{.}}
# TWO: sum=55 answer=42 id=0
# TWO: sum=55 answer=42 id=1

#--- start.s
  .text
  .globl _start
_start:
  call trax_main
  halt

#--- main.s
  .text
  .globl trax_main
trax_main:
  addi sp, sp, -16
  sw ra, 12(sp)
  # sum 1..10 from the .data table
  la t0, numbers
  li t1, 10
  li a0, 0
loop:
  lw t2, 0(t0)
  add a0, a0, t2
  addi t0, t0, 4
  addi t1, t1, -1
  bne t1, zero, loop
  printi a0
  la t3, args
  sw a0, 0(t3)
  call answer          # in lib.o
  printi a0
  sw a0, 4(t3)
  threadid t4
  sw t4, 8(t3)
  la t5, format
  print t5, t3
  lw ra, 12(sp)
  addi sp, sp, 16
  ret

  .data
numbers:
  .word 1, 2, 3, 4, 5, 6, 7, 8, 9, 10
  .section .rodata
format:
  .asciz "sum=%d answer=%d id=%d\n"
  .bss
  .p2align 2
args:
  .space 12

#--- lib.s
  .text
  .globl answer
answer:
  li a0, 0x12345678
  srli a0, a0, 24      # 0x12 = 18
  addi a0, a0, 24
  ret
