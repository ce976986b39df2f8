// Inline asm that TRaX cannot honour is an error at the user's file:line:col, as
// clang reports its own, and trax-cc exits 1 without writing the output: constraints
// the riscv32 front end lets through but TRaX refuses, and what the TRaX assembler
// refuses in the asm text (a bad mnemonic on the second line of a string, an
// immediate out of its field), at -O2 (linking) and -O0 -S.
// RUN: rm -f %t.trax %t.s
// RUN: not trax-cc -O2 %s -o %t.trax 2> %t.O2.txt
// RUN: FileCheck %s < %t.O2.txt
// RUN: not test -e %t.trax
// RUN: not trax-cc -O0 -S %s -o %t.s 2> %t.O0.txt
// RUN: FileCheck %s < %t.O0.txt
// RUN: not test -e %t.s
// The status is 1 (an error), not a crash or a signal.
// RUN: trax-cc -O2 %s -o %t.trax 2>/dev/null || test $? -eq 1
// REQUIRES: trax-cc, trax-backend
#include "trax.hpp"

void trax_main() {
  int r = GetThreadID();
  asm volatile("addi %0, %0, 1\n"
               "bogus %0" : "+r"(r));
  // CHECK-DAG: inline-asm-errors.cpp:[[@LINE-1]]:17: error: unknown instruction 'bogus'
  asm volatile("addi %0, %0, 100000" : "+r"(r));
  // CHECK-DAG: inline-asm-errors.cpp:[[@LINE-1]]:16: error: immediate must be an integer in [-8192, 8191]
  asm volatile("slli %0, %0, %1" : "+r"(r) : "n"(40));
  // CHECK-DAG: inline-asm-errors.cpp:[[@LINE-1]]:16: error: shift amount must be an integer in [0, 31]
  asm volatile("" : "+vr"(r));
  // CHECK-DAG: inline-asm-errors.cpp:[[@LINE-1]]:16: error: unsupported inline asm constraint 'vr'; TRaX supports r and f
  asm volatile("" ::: "gp");
  // CHECK-DAG: inline-asm-errors.cpp:[[@LINE-1]]:16: error: clobber list: RISC-V's gp (x3) has no TRaX counterpart
  register float f asm("f0") = 1.0f;
  asm volatile("fadd %0, %0, %0" : "+f"(f));
  // CHECK-DAG: inline-asm-errors.cpp:[[@LINE-1]]:16: error: TRaX has no floating-point registers ('f0')
  long long wide = r;
  asm volatile("addi %0, %0, 1" : "+r"(wide));
  // CHECK-DAG: inline-asm-errors.cpp:[[@LINE-1]]:16: error: operand %0 (i64) does not fit a TRaX register
  trax_printi(r + static_cast<int>(f) + static_cast<int>(wide));
}
// The assembler's own view follows its error, as with clang.
// CHECK-DAG: <inline asm>:2:1: note: instantiated into assembly here
// CHECK: trax-cc: error: code generation failed (7 errors)
