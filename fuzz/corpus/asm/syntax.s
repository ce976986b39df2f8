# Assembly syntax of docs/isa.md: comments (# and //), hex and expression immediates,
# .equ constants, register names in any case, (reg) operands of the global-register
# instructions, imm(reg) memory operands with symbols folded by .equ.
# REQUIRES: trax-as
# RUN: trax-as --show-encoding %s | FileCheck %s
  .equ FRAME, 32
add a0, a1, a2 // a C++-style comment
# CHECK: add a0, a1, a2 # encoding: [0x01,0x51,0x18,0x00]
addi T0, SP, 0x1f # hex, upper-case register names
# CHECK: addi t0, sp, 31 # encoding: [0x02,0x23,0x7c,0x00]
addi t0, sp, FRAME*2-1
# CHECK: addi t0, sp, 63 # encoding: [0x02,0x23,0xfc,0x00]
lw a0, -FRAME(sp)
# CHECK: lw a0, -32(sp) # encoding: [0x14,0x21,0x80,0xff]
sw a0, 4+4(fp)
# CHECK: sw a0, 8(fp) # encoding: [0x1c,0x31,0x20,0x00]
ginc a0, (a1)
# CHECK: ginc a0, (a1) # encoding: [0x01,0x51,0x00,0x40]
gadd a0, a2, (a1)
# CHECK: gadd a0, a2, (a1) # encoding: [0x01,0x51,0x18,0x42]
gincreset a0, a2, (a1)
# CHECK: gincreset a0, a2, (a1) # encoding: [0x01,0x51,0x18,0x43]
gset a2, (a1)
# CHECK: gset a2, (a1) # encoding: [0x01,0x50,0x18,0x45]
semacq (a3)
# CHECK: semacq (a3) # encoding: [0x01,0x70,0x00,0x49]
semrel (a3)
# CHECK: semrel (a3) # encoding: [0x01,0x70,0x00,0x4a]
print a0, a1
# CHECK: print a0, a1 # encoding: [0x01,0x40,0x14,0x54]
printf a0
# CHECK: printf a0 # encoding: [0x01,0x40,0x00,0x53]
barrier
# CHECK: barrier # encoding: [0x01,0x00,0x00,0x48]
halt
# CHECK: halt # encoding: [0x01,0x00,0x00,0x58]
