// Inline asm in a trax-cc program: register operands ("+r", "=r" with "r" inputs,
// "f", a named register), immediates, memory operands in and out, modifiers and
// clobbers. The TRaX mnemonics are assembled into the object, and the program prints
// what they computed, at -O0 and -O2.
// RUN: trax-cc -O0 %s -o %t.O0
// RUN: trax-sim %t.O0 --tms 1 --tps 1 -q | FileCheck %s
// RUN: trax-cc -O2 %s -o %t.O2
// RUN: trax-sim %t.O2 --tms 1 --tps 1 -q | FileCheck %s
// The asm text is in the object: -S shows it as written, operands substituted.
// RUN: trax-cc -O2 -S %s -o - | FileCheck %s --check-prefix=ASM
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"

namespace {
int table[4] = {10, 20, 30, 40};
}

void trax_main() {
  int r = 41;
  asm volatile("addi %0, %0, 1" : "+r"(r));
  // ASM: addi [[R:[a-z0-9]+]], [[R]], 1
  printf("+r %d\n", r);
  // CHECK: +r 42

  int a = 1000, b = 234, sum;
  asm("add %0, %1, %2" : "=r"(sum) : "r"(a), "r"(b));
  printf("=r %d\n", sum);
  // CHECK-NEXT: =r 1234

  // Immediates: K (a shift amount), n beyond RISC-V's 12 bits (TRaX's are 14),
  // I through %i (add becomes addi), J through %z (the zero register).
  int shifted, big, negative, same;
  asm("slli %0, %1, %2" : "=r"(shifted) : "r"(3), "K"(4));
  asm("addi %0, %1, %2" : "=r"(big) : "r"(sum), "n"(8000));
  asm("add%i2 %0, %1, %2" : "=r"(negative) : "r"(sum), "I"(-34));
  asm("add %0, %1, %z2" : "=r"(same) : "r"(sum), "J"(0));
  // ASM: addi {{[a-z0-9]+}}, {{[a-z0-9]+}}, 8000
  // ASM: addi {{[a-z0-9]+}}, {{[a-z0-9]+}}, -34
  // ASM: add {{[a-z0-9]+}}, {{[a-z0-9]+}}, zero
  printf("imm %d %d %d %d\n", shifted, big, negative, same);
  // CHECK-NEXT: imm 48 9234 1200 1234

  // Memory: a load from a global, a store into one, a load from the stack.
  int loaded;
  asm volatile("lw %0, %1" : "=r"(loaded) : "m"(table[2]));
  asm volatile("sw %1, %0" : "=m"(table[1]) : "r"(sum));
  int local[2] = {5, 6};
  int fromStack;
  asm volatile("lw %0, %1" : "=r"(fromStack) : "m"(local[1]));
  printf("m %d %d %d\n", loaded, table[1], fromStack);
  // CHECK-NEXT: m 30 1234 6

  // Floats live in the general registers: "f" is the same class.
  float x = 1.5f, y;
  asm("fmul %0, %1, %1" : "=f"(y) : "f"(x));
  printf("f %.2f\n", y);
  // CHECK-NEXT: f 2.25

  // A named register: the text uses a1 itself, so the value must be there.
  register int pinned asm("a1") = 5;
  asm volatile("addi a1, a1, 3" : "+r"(pinned));
  // Clobbers: t0 is written behind the compiler's back; r stays intact.
  asm volatile("addi t0, zero, 99" ::: "t0", "memory");
  printf("named %d, kept %d\n", pinned, r);
  // CHECK-NEXT: named 8, kept 42
}
