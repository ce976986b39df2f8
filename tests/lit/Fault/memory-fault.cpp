// A memory fault in a program built with -g names the function, file:line (with the
// inlining chain), the instruction, the address and the memory space; without -g, a hint.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O1 %s -o %t.elf
// RUN: not trax-sim --tms 1 --tps 2 -q %t.elf 2>&1 | FileCheck %s
// RUN: trax-cc -O1 %s -o %t.nodebug.elf
// RUN: not trax-sim --tms 1 --tps 2 -q %t.nodebug.elf 2>&1 | FileCheck %s --check-prefix=NODEBUG
#include <trax.hpp>

__attribute__((noinline)) int readLocal(const int *p) { return *p; }

__attribute__((noinline)) float readGlobal(int address) { return loadf(address, 0); }

void trax_main() {
  int id = atomicinc(0);
  if (id == 0) // local store: past its end
    printf("%d\n", readLocal((const int *)(long)(0x40000 + 4 * loadi(0, 0))));
  else // global memory: past --mem-size
    printf("%f\n", readGlobal(0x7ffffff0));
}

// CHECK: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `lw {{.*}}`: local store access out of range at local address 0x{{[0-9a-f]+}}
// CHECK-NEXT: at readLocal at {{.*}}memory-fault.cpp:10:
// NODEBUG: trax-sim: fault in thread 0
// NODEBUG-NEXT: (no source location: {{.*}}no debug information (compile with trax-cc -g))
