# Bad assembly gets an error located at file:line:col with the line and a caret, and no
# object is written.
# REQUIRES: trax-as
# RUN: not trax-as %s -o %t.o 2>&1 | FileCheck %s --strict-whitespace
# RUN: not ls %t.o

  add a0, a1
# CHECK: errors.s:[[@LINE-1]]:3: error: too few operands for 'add'
  addi a0, a1, 8192
# CHECK: errors.s:[[@LINE-1]]:16: error: immediate must be an integer in [-8192, 8191] or %lo(symbol)
# CHECK-NEXT: {{^}}  addi a0, a1, 8192
# CHECK-NEXT: {{^}}               ^
  slli a0, a1, 32
# CHECK: errors.s:[[@LINE-1]]:16: error: shift amount must be an integer in [0, 31]
  lui a0, -1
# CHECK: errors.s:[[@LINE-1]]:11: error: immediate must be an integer in [0, 1048575] or %hi(symbol)
  beq a0, a1, 8192
# CHECK: errors.s:[[@LINE-1]]:15: error: branch target must be a symbol or an instruction offset in [-8192, 8191]
  jal ra, 524288
# CHECK: errors.s:[[@LINE-1]]:11: error: jump target must be a symbol or an instruction offset in [-524288, 524287]
  frobnicate a0, a1
# CHECK: errors.s:[[@LINE-1]]:3: error: unknown instruction 'frobnicate'
  add a0, a1, r64
# CHECK: errors.s:[[@LINE-1]]:15: error: invalid operand for 'add'
  add a0, a1, a2, a3
# CHECK: errors.s:[[@LINE-1]]:19: error: invalid operand for 'add'
  lw a0, 4(a9)
# CHECK: errors.s:[[@LINE-1]]:12: error: expected a base register
  lw a0, 4(a1
# CHECK: errors.s:[[@LINE-1]]:14: error: expected ')'
  addi a0, a1, %mid(x)
# CHECK: errors.s:[[@LINE-1]]:17: error: unknown operator '%mid' (expected %hi or %lo)
  lui a0, %lo(x)
# CHECK: errors.s:[[@LINE-1]]:11: error: immediate must be an integer in [0, 1048575] or %hi(symbol)
  li a0, 0x100000000
# CHECK: errors.s:[[@LINE-1]]:10: error: immediate does not fit in 32 bits
  li a0, sym
# CHECK: errors.s:[[@LINE-1]]:10: error: 'li' needs a constant (use 'la' for a symbol)
  mv a0
# CHECK: errors.s:[[@LINE-1]]:3: error: 'mv' takes 2 operands
  ret a0
# CHECK: errors.s:[[@LINE-1]]:7: error: 'ret' takes 0 operands
  la a0, -4
# CHECK: errors.s:[[@LINE-1]]:10: error: address does not fit in 32 bits
  ginc a0, a1
# CHECK: errors.s:[[@LINE-1]]:12: error: invalid operand for 'ginc'
