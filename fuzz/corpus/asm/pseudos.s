# The pseudo-instructions of docs/isa.md expand to the instructions docs/tools.md lists.
# REQUIRES: trax-as
# RUN: trax-as --show-encoding %s | FileCheck %s

nop
# CHECK: addi zero, zero, 0 # encoding: [0x02,0x00,0x00,0x00]
mv a0, s27
# CHECK-NEXT: addi a0, s27, 0 # encoding: [0x02,0xf1,0x03,0x00]
fmv t0, a1
# CHECK-NEXT: addi t0, a1, 0 # encoding: [0x02,0x53,0x00,0x00]
jr t1
# CHECK-NEXT: jalr zero, t1, 0 # encoding: [0x18,0xd0,0x00,0x00]
ret
# CHECK-NEXT: jalr zero, ra, 0 # encoding: [0x18,0x10,0x00,0x00]
j 5
# CHECK-NEXT: jal zero, 5 # encoding: [0x29,0x50,0x00,0x00]
call -2
# CHECK-NEXT: jal ra, -2 # encoding: [0x69,0xe0,0xff,0xff]
# li: one addi when the value fits 14 bits signed ...
li a0, 8191
# CHECK-NEXT: addi a0, zero, 8191 # encoding: [0x02,0x01,0xfc,0x7f]
li a0, -8192
# CHECK-NEXT: addi a0, zero, -8192 # encoding: [0x02,0x01,0x00,0x80]
# ... else lui plus a non-negative low part (no carry correction), or lui alone.
li a1, 0x12345678
# CHECK-NEXT: lui a1, 74565 # encoding: [0x68,0x51,0x34,0x12]
# CHECK-NEXT: addi a1, a1, 1656 # encoding: [0x42,0x51,0xe0,0x19]
li a2, -1
# CHECK-NEXT: addi a2, zero, -1 # encoding: [0x82,0x01,0xfc,0xff]
li a2, 0xffffffff
# CHECK-NEXT: lui a2, 1048575 # encoding: [0xa8,0xf1,0xff,0xff]
# CHECK-NEXT: addi a2, a2, 4095 # encoding: [0x82,0x61,0xfc,0x3f]
li a3, 0x7f000
# CHECK-NEXT: lui a3, 127 # encoding: [0xe8,0xf1,0x07,0x00]
# CHECK-NOT: addi a3
la a4, table
# CHECK: lui a4, %hi(table) # encoding: [0x28,0bAAAA0010,A,A]
# CHECK-NEXT: fixup A - offset: 0, value: %hi(table), kind: fixup_trax_hi20
# CHECK-NEXT: addi a4, a4, %lo(table) # encoding: [0x02,0x82,0bAAAAAA00,A]
# CHECK-NEXT: fixup A - offset: 0, value: %lo(table), kind: fixup_trax_lo12
# Register names: numbers and software names are the same registers.
add r4, r2, r63
# CHECK-NEXT: add a0, sp, s27 # encoding: [0x01,0x21,0xfc,0x00]
add zero, ra, fp
# CHECK-NEXT: add zero, ra, fp # encoding: [0x01,0x10,0x0c,0x00]
