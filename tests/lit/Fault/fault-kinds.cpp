// Every kind of fault in the functional mode names the thread, the pc, the instruction, what
// went wrong, and the function and file:line. One program, the case chosen by --width.
// (Memory faults: memory-fault.cpp and global-fault.cpp; the barrier deadlock: deadlock.cpp;
// --max-instructions: instruction-limit.cpp.)
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O1 %s -o %t.elf
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 1 %t.elf 2>&1 | FileCheck %s --check-prefix=ILLEGAL
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 2 %t.elf 2>&1 | FileCheck %s --check-prefix=FEATURE
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 3 %t.elf 2>&1 | FileCheck %s --check-prefix=MISALIGNED
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 4 %t.elf 2>&1 | FileCheck %s --check-prefix=STACK
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 5 %t.elf 2>&1 | FileCheck %s --check-prefix=JUMP
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 6 %t.elf 2>&1 | FileCheck %s --check-prefix=DIVIDE
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 7 %t.elf 2>&1 | FileCheck %s --check-prefix=GLOBALREG
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 8 %t.elf 2>&1 | FileCheck %s --check-prefix=SEMAPHORE
// RUN: not trax-sim -q --tms 1 --tps 1 --height 1 --width 9 %t.elf 2>&1 | FileCheck %s --check-prefix=PRINT
// RUN: not trax-sim -q --tms 1 --tps 2 --height 1 --width 10 %t.elf 2>&1 | FileCheck %s --check-prefix=SEMDEADLOCK
// A fault is exit status 1 (2 is for bad input):
// RUN: sh -c 'trax-sim -q --tms 1 --tps 1 --height 1 --width 6 %t.elf 2>/dev/null; test $? -eq 1'
#include <trax.hpp>

__attribute__((noinline)) void illegal() { asm volatile(".word 0"); }
__attribute__((noinline)) void fmaWithoutFeature() { asm volatile(".word 0x30"); }
__attribute__((noinline)) int misaligned(const char *p) { return *(const volatile int *)(p + 2); }
__attribute__((noinline)) int recurse(int n) {
  volatile char frame[4096];
  frame[n & 4095] = static_cast<char>(n);
  return recurse(n + 1) + frame[0];
}
__attribute__((noinline)) void jumpTo(int address) { reinterpret_cast<void (*)()>(address)(); }
__attribute__((noinline)) int divide(int a) { return a / (a - loadi(TRAX_XRES)); }
__attribute__((noinline)) int globalRegister(int k) { return atomicinc(k); }
__attribute__((noinline)) void release(int sem) { trax_semrel(sem); }
__attribute__((noinline)) void badPrint(int address) {
  unsigned words[1] = {0};
  __trax_print(reinterpret_cast<const char *>(address), words);
}
__attribute__((noinline)) void acquireTwice(int sem) {
  trax_semacq(sem);
  if (atomicinc(1) == 0)
    trax_semacq(sem); // waits for itself; the other thread waits for it
}

void trax_main() {
  static const char bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  const int which = loadi(TRAX_XRES);
  switch (which) {
  case 1: illegal(); break;
  case 2: fmaWithoutFeature(); break;
  case 3: printf("%d\n", misaligned(bytes)); break;
  case 4: printf("%d\n", recurse(0)); break;
  case 5: jumpTo(which << 24); break;
  case 6: printf("%d\n", divide(which)); break;
  case 7: printf("%d\n", globalRegister(which * 100)); break;
  case 8: release(which - 8); break;
  case 9: badPrint(which - 9); break;
  case 10: acquireTwice(0); break;
  }
}

// ILLEGAL: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `{{.*}}`: illegal instruction: word 0x00000000
// ILLEGAL-NEXT: at illegal at {{.*}}fault-kinds.cpp:21:
// FEATURE: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `fmadd {{.*}}`: instruction needs a chip feature that is off (run with --fma)
// FEATURE-NEXT: at fmaWithoutFeature at {{.*}}fault-kinds.cpp:22:
// MISALIGNED: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `lw {{.*}}`: misaligned local store access at local address 0x{{[0-9a-f]+}}
// MISALIGNED-NEXT: at misaligned at {{.*}}fault-kinds.cpp:23:
// STACK: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `{{.*}}`: stack overflow: sp = 0x{{[0-9a-f]+}} left
// STACK-NEXT: at recurse at {{.*}}fault-kinds.cpp:24
// JUMP: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `jalr {{.*}}`: jump outside .text: target 0x05000000
// JUMP-NEXT: at jumpTo at {{.*}}fault-kinds.cpp:29:
// DIVIDE: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `div {{.*}}`: integer division by zero
// DIVIDE-NEXT: at divide at {{.*}}fault-kinds.cpp:30:
// GLOBALREG: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `ginc {{.*}}`: global register or semaphore number out of range: 700 (--num-globals is 8)
// GLOBALREG-NEXT: at {{.*}}inlined into globalRegister at {{.*}}fault-kinds.cpp:31:
// SEMAPHORE: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `semrel {{.*}}`: release of a semaphore that is not held: semaphore 0
// SEMAPHORE-NEXT: at {{.*}}inlined into release at {{.*}}fault-kinds.cpp:32:
// PRINT: trax-sim: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `print {{.*}}`: local store access out of range at local address 0x00000000
// PRINT-NEXT: at badPrint at {{.*}}fault-kinds.cpp:35:
// SEMDEADLOCK: trax-sim: fault in thread {{[01]}} {{.*}} `semacq {{.*}}`: deadlock; 0 threads wait at a barrier, 2 wait for a semaphore, 0 have halted
// SEMDEADLOCK: 1 thread waits for a semaphore at pc 0x{{[0-9a-f]+}} in trax_semacq at {{.*}}, inlined into acquireTwice at {{.*}}fault-kinds.cpp:38:3: thread 1
// SEMDEADLOCK: 1 thread waits for a semaphore at pc 0x{{[0-9a-f]+}} in trax_semacq at {{.*}}, inlined into acquireTwice at {{.*}}fault-kinds.cpp:40:5: thread 0
