# The tiny start-up code of docs/isa.md "Executables": call trax_main, then halt.
  .text
  .globl _start
_start:
  call trax_main
  halt
