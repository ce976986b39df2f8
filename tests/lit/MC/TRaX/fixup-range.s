# Branches to labels in the same section are resolved by the assembler; one that cannot
# reach is a located error (the linker checks the same for relocations, Link/errors.test).
# REQUIRES: trax-as
# RUN: not trax-as %s -o %t.o 2>&1 | FileCheck %s
start:
  j done
  beq a0, a1, far
# CHECK: fixup-range.s:[[@LINE-1]]:3: error: branch target out of range (10002 instructions; 14-bit signed field)
  beq a0, a1, start
  .space 40000
far:
done:
  ret
