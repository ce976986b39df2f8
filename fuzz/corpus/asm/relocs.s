# Symbol operands become the relocations of docs/isa.md; branches within a section are
# resolved by the assembler. trax-objdump shows both.
# REQUIRES: trax-as, trax-objdump
# RUN: trax-as %s -o %t.o
# RUN: trax-objdump -d -r %t.o | FileCheck %s
# RUN: trax-objdump -r %t.o | FileCheck %s --check-prefix=RELOCS
# RUN: trax-objdump -t -h %t.o | FileCheck %s --check-prefix=SYMS

  .text
  .globl f
f:
  la a0, table
  lw a1, %lo(table+8)(a0)
  beq a0, a1, local
  bne a0, zero, external_label
  call external_fn
  j f
local:
  ret

  .data
table:
  .word 1, 2, f, external_data+4

# CHECK: 00000000 <f>:
# CHECK-NEXT: 0: {{.*}} lui a0, 0
# CHECK-NEXT: 00000000: R_TRAX_HI20 .data
# CHECK-NEXT: 4: {{.*}} addi a0, a0, 0
# CHECK-NEXT: 00000004: R_TRAX_LO12 .data
# CHECK-NEXT: 8: {{.*}} lw a1, 0(a0)
# CHECK-NEXT: 00000008: R_TRAX_LO12 .data+0x8
# A local branch is resolved: +4 words from 0xc is 0x1c.
# CHECK-NEXT: c: {{[0-9a-f]+}} beq a0, a1, 0x1c <local>
# CHECK-NEXT: 10: {{.*}} bne a0, zero, 0x10
# CHECK-NEXT: 00000010: R_TRAX_BRANCH external_label
# CHECK-NEXT: 14: {{.*}} jal ra, 0x14
# CHECK-NEXT: 00000014: R_TRAX_JUMP external_fn
# A global symbol may be preempted: the jump to f stays a relocation.
# CHECK-NEXT: 18: {{.*}} jal zero, 0x18
# CHECK-NEXT: 00000018: R_TRAX_JUMP f
# CHECK: 0000001c <local>:
# CHECK-NEXT: 1c: {{.*}} jalr zero, ra, 0

# RELOCS: RELOCATION RECORDS FOR [.text]:
# RELOCS: 00000000 R_TRAX_HI20 .data
# RELOCS: RELOCATION RECORDS FOR [.data]:
# RELOCS-NEXT: OFFSET
# RELOCS-NEXT: 00000008 R_TRAX_32 f
# RELOCS-NEXT: 0000000c R_TRAX_32 external_data+0x4

# SYMS: .text {{.*}} TEXT
# SYMS: .data {{.*}} DATA
# SYMS: 00000000 g .text 00000000 f
# SYMS: 00000000 g *UND* 00000000 external_fn
