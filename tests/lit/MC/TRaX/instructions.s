# Round trip of every instruction: assembly -> encoding -> object -> disassembly.
# CHECK lines come from scripts/update-checks.py (review them against docs/isa.csv; the
# table itself is checked bit for bit by isa-table.test).
# REQUIRES: trax-as, trax-objdump
# RUN: trax-as --mattr=+fma --show-encoding %s | FileCheck %s
# RUN: trax-as --mattr=+fma %s -o %t.o
# RUN: trax-objdump -d --no-show-raw-insn %t.o | FileCheck %s --check-prefix=DIS

add a0, s1, t2
# CHECK: add a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x00]
sub a0, s1, t2
# CHECK: sub a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x01]
and a0, s1, t2
# CHECK: and a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x02]
or a0, s1, t2
# CHECK: or a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x03]
xor a0, s1, t2
# CHECK: xor a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x04]
sll a0, s1, t2
# CHECK: sll a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x05]
srl a0, s1, t2
# CHECK: srl a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x06]
sra a0, s1, t2
# CHECK: sra a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x07]
slt a0, s1, t2
# CHECK: slt a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x08]
sltu a0, s1, t2
# CHECK: sltu a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x09]
mul a0, s1, t2
# CHECK: mul a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x10]
mulh a0, s1, t2
# CHECK: mulh a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x11]
mulhu a0, s1, t2
# CHECK: mulhu a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x12]
div a0, s1, t2
# CHECK: div a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x14]
divu a0, s1, t2
# CHECK: divu a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x15]
rem a0, s1, t2
# CHECK: rem a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x16]
remu a0, s1, t2
# CHECK: remu a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x17]
fadd a0, s1, t2
# CHECK: fadd a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x20]
fsub a0, s1, t2
# CHECK: fsub a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x21]
fmul a0, s1, t2
# CHECK: fmul a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x22]
fdiv a0, s1, t2
# CHECK: fdiv a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x23]
fdiva a0, s1, t2
# CHECK: fdiva a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x24]
fmin a0, s1, t2
# CHECK: fmin a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x25]
fmax a0, s1, t2
# CHECK: fmax a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x26]
fsgnj a0, s1, t2
# CHECK: fsgnj a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x27]
feq a0, s1, t2
# CHECK: feq a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x28]
flt a0, s1, t2
# CHECK: flt a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x29]
fle a0, s1, t2
# CHECK: fle a0, s1, t2 # encoding: [0x01,0x51,0x3a,0x2a]
fabs a0, s1
# CHECK: fabs a0, s1 # encoding: [0x01,0x51,0x02,0x30]
fneg a0, s1
# CHECK: fneg a0, s1 # encoding: [0x01,0x51,0x02,0x31]
fsqrt a0, s1
# CHECK: fsqrt a0, s1 # encoding: [0x01,0x51,0x02,0x32]
frcp a0, s1
# CHECK: frcp a0, s1 # encoding: [0x01,0x51,0x02,0x33]
frsqrt a0, s1
# CHECK: frsqrt a0, s1 # encoding: [0x01,0x51,0x02,0x34]
frcpa a0, s1
# CHECK: frcpa a0, s1 # encoding: [0x01,0x51,0x02,0x35]
frsqrta a0, s1
# CHECK: frsqrta a0, s1 # encoding: [0x01,0x51,0x02,0x36]
fcvt.s.w a0, s1
# CHECK: fcvt.s.w a0, s1 # encoding: [0x01,0x51,0x02,0x38]
fcvt.s.wu a0, s1
# CHECK: fcvt.s.wu a0, s1 # encoding: [0x01,0x51,0x02,0x39]
fcvt.w.s a0, s1
# CHECK: fcvt.w.s a0, s1 # encoding: [0x01,0x51,0x02,0x3a]
fcvt.wu.s a0, s1
# CHECK: fcvt.wu.s a0, s1 # encoding: [0x01,0x51,0x02,0x3b]
ginc a0, (s1)
# CHECK: ginc a0, (s1) # encoding: [0x01,0x51,0x02,0x40]
gdec a0, (s1)
# CHECK: gdec a0, (s1) # encoding: [0x01,0x51,0x02,0x41]
gadd a0, t2, (s1)
# CHECK: gadd a0, t2, (s1) # encoding: [0x01,0x51,0x3a,0x42]
gincreset a0, t2, (s1)
# CHECK: gincreset a0, t2, (s1) # encoding: [0x01,0x51,0x3a,0x43]
gread a0, (s1)
# CHECK: gread a0, (s1) # encoding: [0x01,0x51,0x02,0x44]
gset t2, (s1)
# CHECK: gset t2, (s1) # encoding: [0x01,0x50,0x3a,0x45]
barrier
# CHECK: barrier # encoding: [0x01,0x00,0x00,0x48]
semacq (s1)
# CHECK: semacq (s1) # encoding: [0x01,0x50,0x02,0x49]
semrel (s1)
# CHECK: semrel (s1) # encoding: [0x01,0x50,0x02,0x4a]
threadid a0
# CHECK: threadid a0 # encoding: [0x01,0x01,0x00,0x4c]
coreid a0
# CHECK: coreid a0 # encoding: [0x01,0x01,0x00,0x4d]
l2id a0
# CHECK: l2id a0 # encoding: [0x01,0x01,0x00,0x4e]
rand a0
# CHECK: rand a0 # encoding: [0x01,0x01,0x00,0x50]
clock a0
# CHECK: clock a0 # encoding: [0x01,0x01,0x00,0x51]
printi s1
# CHECK: printi s1 # encoding: [0x01,0x50,0x02,0x52]
printf s1
# CHECK: printf s1 # encoding: [0x01,0x50,0x02,0x53]
print s1, t2
# CHECK: print s1, t2 # encoding: [0x01,0x50,0x3a,0x54]
halt
# CHECK: halt # encoding: [0x01,0x00,0x00,0x58]
addi a0, s1, -7
# CHECK: addi a0, s1, -7 # encoding: [0x02,0x51,0xe6,0xff]
andi a0, s1, -7
# CHECK: andi a0, s1, -7 # encoding: [0x03,0x51,0xe6,0xff]
ori a0, s1, -7
# CHECK: ori a0, s1, -7 # encoding: [0x04,0x51,0xe6,0xff]
xori a0, s1, -7
# CHECK: xori a0, s1, -7 # encoding: [0x05,0x51,0xe6,0xff]
slti a0, s1, -7
# CHECK: slti a0, s1, -7 # encoding: [0x06,0x51,0xe6,0xff]
sltiu a0, s1, -7
# CHECK: sltiu a0, s1, -7 # encoding: [0x07,0x51,0xe6,0xff]
slli a0, s1, 13
# CHECK: slli a0, s1, 13 # encoding: [0x08,0x51,0x36,0x00]
srli a0, s1, 13
# CHECK: srli a0, s1, 13 # encoding: [0x09,0x51,0x36,0x00]
srai a0, s1, 13
# CHECK: srai a0, s1, 13 # encoding: [0x0a,0x51,0x36,0x00]
lb a0, -7(s1)
# CHECK: lb a0, -7(s1) # encoding: [0x10,0x51,0xe6,0xff]
lbu a0, -7(s1)
# CHECK: lbu a0, -7(s1) # encoding: [0x11,0x51,0xe6,0xff]
lh a0, -7(s1)
# CHECK: lh a0, -7(s1) # encoding: [0x12,0x51,0xe6,0xff]
lhu a0, -7(s1)
# CHECK: lhu a0, -7(s1) # encoding: [0x13,0x51,0xe6,0xff]
lw a0, -7(s1)
# CHECK: lw a0, -7(s1) # encoding: [0x14,0x51,0xe6,0xff]
ldg a0, -7(s1)
# CHECK: ldg a0, -7(s1) # encoding: [0x15,0x51,0xe6,0xff]
jalr a0, s1, -7
# CHECK: jalr a0, s1, -7 # encoding: [0x18,0x51,0xe6,0xff]
sb t2, -7(s1)
# CHECK: sb t2, -7(s1) # encoding: [0x9a,0x53,0xe6,0xff]
sh t2, -7(s1)
# CHECK: sh t2, -7(s1) # encoding: [0x9b,0x53,0xe6,0xff]
sw t2, -7(s1)
# CHECK: sw t2, -7(s1) # encoding: [0x9c,0x53,0xe6,0xff]
stg t2, -7(s1)
# CHECK: stg t2, -7(s1) # encoding: [0x9d,0x53,0xe6,0xff]
beq s1, t2, 3
# CHECK: beq s1, t2, 3 # encoding: [0x60,0xe9,0x0c,0x00]
bne s1, t2, 3
# CHECK: bne s1, t2, 3 # encoding: [0x61,0xe9,0x0c,0x00]
blt s1, t2, 3
# CHECK: blt s1, t2, 3 # encoding: [0x62,0xe9,0x0c,0x00]
bge s1, t2, 3
# CHECK: bge s1, t2, 3 # encoding: [0x63,0xe9,0x0c,0x00]
bltu s1, t2, 3
# CHECK: bltu s1, t2, 3 # encoding: [0x64,0xe9,0x0c,0x00]
bgeu s1, t2, 3
# CHECK: bgeu s1, t2, 3 # encoding: [0x65,0xe9,0x0c,0x00]
lui a0, 0xabcde
# CHECK: lui a0, 703710 # encoding: [0x28,0xe1,0xcd,0xab]
jal a0, 3
# CHECK: jal a0, 3 # encoding: [0x29,0x31,0x00,0x00]
fmadd a0, s1, t2, r63
# CHECK: fmadd a0, s1, t2, s27 # encoding: [0x30,0x51,0x3a,0x3f]
fmsub a0, s1, t2, r63
# CHECK: fmsub a0, s1, t2, s27 # encoding: [0x31,0x51,0x3a,0x3f]
fnmadd a0, s1, t2, r63
# CHECK: fnmadd a0, s1, t2, s27 # encoding: [0x32,0x51,0x3a,0x3f]
fnmsub a0, s1, t2, r63
# CHECK: fnmsub a0, s1, t2, s27 # encoding: [0x33,0x51,0x3a,0x3f]

# DIS: {{.*}} file format elf32-trax
# DIS: Disassembly of section .text:
# DIS-NEXT: 0: add a0, s1, t2
# DIS-NEXT: 4: sub a0, s1, t2
# DIS-NEXT: 8: and a0, s1, t2
# DIS-NEXT: c: or a0, s1, t2
# DIS-NEXT: 10: xor a0, s1, t2
# DIS-NEXT: 14: sll a0, s1, t2
# DIS-NEXT: 18: srl a0, s1, t2
# DIS-NEXT: 1c: sra a0, s1, t2
# DIS-NEXT: 20: slt a0, s1, t2
# DIS-NEXT: 24: sltu a0, s1, t2
# DIS-NEXT: 28: mul a0, s1, t2
# DIS-NEXT: 2c: mulh a0, s1, t2
# DIS-NEXT: 30: mulhu a0, s1, t2
# DIS-NEXT: 34: div a0, s1, t2
# DIS-NEXT: 38: divu a0, s1, t2
# DIS-NEXT: 3c: rem a0, s1, t2
# DIS-NEXT: 40: remu a0, s1, t2
# DIS-NEXT: 44: fadd a0, s1, t2
# DIS-NEXT: 48: fsub a0, s1, t2
# DIS-NEXT: 4c: fmul a0, s1, t2
# DIS-NEXT: 50: fdiv a0, s1, t2
# DIS-NEXT: 54: fdiva a0, s1, t2
# DIS-NEXT: 58: fmin a0, s1, t2
# DIS-NEXT: 5c: fmax a0, s1, t2
# DIS-NEXT: 60: fsgnj a0, s1, t2
# DIS-NEXT: 64: feq a0, s1, t2
# DIS-NEXT: 68: flt a0, s1, t2
# DIS-NEXT: 6c: fle a0, s1, t2
# DIS-NEXT: 70: fabs a0, s1
# DIS-NEXT: 74: fneg a0, s1
# DIS-NEXT: 78: fsqrt a0, s1
# DIS-NEXT: 7c: frcp a0, s1
# DIS-NEXT: 80: frsqrt a0, s1
# DIS-NEXT: 84: frcpa a0, s1
# DIS-NEXT: 88: frsqrta a0, s1
# DIS-NEXT: 8c: fcvt.s.w a0, s1
# DIS-NEXT: 90: fcvt.s.wu a0, s1
# DIS-NEXT: 94: fcvt.w.s a0, s1
# DIS-NEXT: 98: fcvt.wu.s a0, s1
# DIS-NEXT: 9c: ginc a0, (s1)
# DIS-NEXT: a0: gdec a0, (s1)
# DIS-NEXT: a4: gadd a0, t2, (s1)
# DIS-NEXT: a8: gincreset a0, t2, (s1)
# DIS-NEXT: ac: gread a0, (s1)
# DIS-NEXT: b0: gset t2, (s1)
# DIS-NEXT: b4: barrier
# DIS-NEXT: b8: semacq (s1)
# DIS-NEXT: bc: semrel (s1)
# DIS-NEXT: c0: threadid a0
# DIS-NEXT: c4: coreid a0
# DIS-NEXT: c8: l2id a0
# DIS-NEXT: cc: rand a0
# DIS-NEXT: d0: clock a0
# DIS-NEXT: d4: printi s1
# DIS-NEXT: d8: printf s1
# DIS-NEXT: dc: print s1, t2
# DIS-NEXT: e0: halt
# DIS-NEXT: e4: addi a0, s1, -7
# DIS-NEXT: e8: andi a0, s1, -7
# DIS-NEXT: ec: ori a0, s1, -7
# DIS-NEXT: f0: xori a0, s1, -7
# DIS-NEXT: f4: slti a0, s1, -7
# DIS-NEXT: f8: sltiu a0, s1, -7
# DIS-NEXT: fc: slli a0, s1, 13
# DIS-NEXT: 100: srli a0, s1, 13
# DIS-NEXT: 104: srai a0, s1, 13
# DIS-NEXT: 108: lb a0, -7(s1)
# DIS-NEXT: 10c: lbu a0, -7(s1)
# DIS-NEXT: 110: lh a0, -7(s1)
# DIS-NEXT: 114: lhu a0, -7(s1)
# DIS-NEXT: 118: lw a0, -7(s1)
# DIS-NEXT: 11c: ldg a0, -7(s1)
# DIS-NEXT: 120: jalr a0, s1, -7
# DIS-NEXT: 124: sb t2, -7(s1)
# DIS-NEXT: 128: sh t2, -7(s1)
# DIS-NEXT: 12c: sw t2, -7(s1)
# DIS-NEXT: 130: stg t2, -7(s1)
# DIS-NEXT: 134: beq s1, t2, 0x140
# DIS-NEXT: 138: bne s1, t2, 0x144
# DIS-NEXT: 13c: blt s1, t2, 0x148
# DIS-NEXT: 140: bge s1, t2, 0x14c
# DIS-NEXT: 144: bltu s1, t2, 0x150
# DIS-NEXT: 148: bgeu s1, t2, 0x154
# DIS-NEXT: 14c: lui a0, 703710
# DIS-NEXT: 150: jal a0, 0x15c
# DIS-NEXT: 154: fmadd a0, s1, t2, s27
# DIS-NEXT: 158: fmsub a0, s1, t2, s27
# DIS-NEXT: 15c: fnmadd a0, s1, t2, s27
# DIS-NEXT: 160: fnmsub a0, s1, t2, s27
