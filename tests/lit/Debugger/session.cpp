// A scripted debugger session on a -O0 program: a line breakpoint, locals, registers,
// next/step (past the callee's prologue), the call chain, finish, a watchpoint on a
// global-memory word, x/N, and switching threads.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O0 %s -o %t.elf
// RUN: sed -n 's|^// DBG: ||p' %s > %t.dbg
// RUN: trax-sim --tms 1 --tps 2 --quantum 1 -q %t.elf --debug-script %t.dbg | FileCheck %s
#include <trax.hpp>

struct Pair {
  int first;
  float second;
};

__attribute__((noinline)) int sum(int n) {
  int total = 0;
  for (int k = 1; k <= n; ++k)
    total += k;
  return total;
}

__attribute__((noinline)) int twice(Pair p) { return sum(p.first) * 2; }

void trax_main() {
  int id = atomicinc(0);
  Pair p{id + 3, 1.5f};
  int result = twice(p);
  storei(result, 0, 60 + id);
  trax_printi(result);
}

// DBG: break session.cpp:18
// DBG: run
// CHECK: (trax-db) run
// CHECK: Thread 0 hit Breakpoint 1, sum (n=3) at {{.*}}session.cpp:18
// CHECK-NEXT: 18{{.*}}total += k;
// DBG: info locals
// CHECK: total = 0
// CHECK-NEXT: k = 1
// DBG: p k
// CHECK: k = 1
// DBG: p/x $sp
// CHECK: $sp = 0xff{{[0-9a-f]+}}
// DBG: info registers a0
// CHECK: a0 0x00000003 3
// DBG: bt
// CHECK: #0  sum (n=3) at {{.*}}session.cpp:18
// CHECK-NEXT: #1  0x{{[0-9a-f]+}} in twice (p={first = 3, second = 1.5}) at {{.*}}session.cpp:22
// CHECK-NEXT: #2  0x{{[0-9a-f]+}} in trax_main () at {{.*}}session.cpp:27
// DBG: thread 1
// CHECK: [Switching to thread 1 (TM 0), runnable]
// DBG: info threads
// CHECK: * 1  runnable at 0x{{[0-9a-f]+}} in sum at {{.*}}session.cpp:18, {{[0-9]+}} instructions
// CHECK-NEXT: 0  runnable at 0x{{[0-9a-f]+}} in sum at {{.*}}session.cpp:18
// With --quantum 1 thread 1 ran in step with thread 0: it is just past its first visit of
// line 18, so it stops at the second (total = 1).
// DBG: continue
// CHECK: Thread 1 hit Breakpoint 1, sum (n=4) at {{.*}}session.cpp:18
// DBG: p total
// CHECK: total = 1
// DBG: thread 0
// CHECK: [Switching to thread 0 (TM 0), runnable]
// CHECK-NEXT: #0  sum (n=3) at {{.*}}session.cpp:18
// DBG: next
// CHECK: (trax-db) next
// CHECK-NEXT: 17{{.*}}for (int k = 1; k <= n; ++k)
// Only the chosen thread stops at breakpoints: thread 0 ran on while thread 1 was chosen.
// DBG: c
// CHECK: Thread 0 hit Breakpoint 1, sum (n=3) at {{.*}}session.cpp:18
// DBG: p total
// CHECK: total = 3
// DBG: up
// CHECK: #1  0x{{[0-9a-f]+}} in twice (p={first = 3, second = 1.5}) at {{.*}}session.cpp:22
// DBG: p p.second
// CHECK: p.second = 1.5
// DBG: delete 1
// DBG: finish
// CHECK: Run till exit from #0  sum (n=3) at {{.*}}session.cpp:18
// CHECK: twice (p={first = 3, second = 1.5}) at {{.*}}session.cpp:22
// CHECK: Value returned is $a0 = 6
// DBG: step
// CHECK: (trax-db) step
// CHECK-NEXT: trax_main () at {{.*}}session.cpp:28
// CHECK-NEXT: 28{{.*}}storei(result, 0, 60 + id);
// DBG: watch global:60
// CHECK: Watchpoint 2: global:0x0000003c (now 0x00000000 = 0)
// DBG: continue
// CHECK: Thread 0 hit Watchpoint 2: global:0x0000003c
// CHECK: Old value = 0x00000000 (0)
// CHECK-NEXT: New value = 0x0000000c (12)
// CHECK-NEXT: written by thread 0 at pc 0x{{[0-9a-f]+}} `stg {{.*}}` in storei at {{.*}}intrinsics.hpp:{{[0-9]+}}
// CHECK-NEXT: trax_main () at {{.*}}session.cpp:29
// DBG: x/2d global:60
// CHECK: global:0x0000003c: 12 0
// DBG: break sum
// CHECK: Breakpoint 3 at 0x{{[0-9a-f]+}}: sum
// DBG: info breakpoints
// CHECK: 2 watchpoint global:0x0000003c (hit 1 time)
// CHECK-NEXT: 3 breakpoint sum at 0x{{[0-9a-f]+}} (hit 0 times)
// DBG: continue
// CHECK: 12
// CHECK: [Thread 0 halted after {{[0-9]+}} instructions; the other threads run on
// DBG: continue
// CHECK: 20
// CHECK: [All 2 threads halted; {{[0-9]+}} instructions]
// DBG: quit
