# The fused multiply-adds (docs/isa.csv feature `fma`) assemble only with -mattr=+fma; without
# it each is an error at its line and column, and no object is written. With +fma the
# object's e_flags carry EF_TRAX_FMA (bit 0).
# REQUIRES: trax-as
# RUN: not trax-as %s -o %t.o 2>&1 | FileCheck %s --check-prefix=ERR --implicit-check-not=error:
# RUN: not ls %t.o
# RUN: trax-as --mattr=+fma %s -o %t.fma.o
# RUN: llvm-readelf -h %t.fma.o | FileCheck %s --check-prefix=FLAGS
# RUN: trax-as -mattr=+fma --show-encoding %s | FileCheck %s --check-prefix=ENC

  add a0, a1, a2
  fmadd a0, a1, a2, a3
# ERR: feature-fma.s:[[@LINE-1]]:3: error: instruction 'fmadd' requires -mattr=+fma
  fmsub a0, a1, a2, a3
# ERR: feature-fma.s:[[@LINE-1]]:3: error: instruction 'fmsub' requires -mattr=+fma
 fnmadd a0, a1, a2, a3
# ERR: feature-fma.s:[[@LINE-1]]:2: error: instruction 'fnmadd' requires -mattr=+fma
  fnmsub a0, a1, a2, a3
# ERR: feature-fma.s:[[@LINE-1]]:3: error: instruction 'fnmsub' requires -mattr=+fma

# FLAGS: Flags: 0x1
# ENC: fmadd a0, a1, a2, a3 # encoding: [0x30,0x51,0x18,0x07]
# ENC: fmsub a0, a1, a2, a3 # encoding: [0x31,0x51,0x18,0x07]
# ENC: fnmadd a0, a1, a2, a3 # encoding: [0x32,0x51,0x18,0x07]
# ENC: fnmsub a0, a1, a2, a3 # encoding: [0x33,0x51,0x18,0x07]
