// Bad debugger commands get one clear line each and the session goes on; a fault stops
// the session at the faulting thread (post mortem: bt and print still work).
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -g -O0 %s -o %t.elf
// RUN: sed -n 's|^// DBG: ||p' %s > %t.dbg
// RUN: not trax-sim --tms 1 --tps 1 -q %t.elf --debug-script %t.dbg | FileCheck %s
// RUN: not trax-sim -q %t.elf --debug-script %t.missing 2>&1 | FileCheck %s --check-prefix=MISSING
// RUN: not trax-sim -q %t.elf --debug --timing < /dev/null 2>&1 | FileCheck %s --check-prefix=TIMING
// RUN: not trax-sim --tms 1 --tps 2 -q %t.elf --debug --debug-thread 2 < /dev/null 2>&1 | FileCheck %s --check-prefix=THREAD
#include <trax.hpp>

__attribute__((noinline)) int deref(int *p) { return *p; }

void trax_main() {
  int *bad = (int *)4;
  trax_printi(deref(bad));
}

// MISSING: trax-sim: error: {{.*}}.missing: cannot read the debugger script
// TIMING: trax-sim: error: --debug runs the functional model; drop --timing
// THREAD: trax-sim: error: --debug-thread 2: the chip has threads 0-1

// DBG: frobnicate
// CHECK: error: unknown command "frobnicate" (try help)
// DBG: break
// CHECK: error: break needs a location: FILE:LINE, LINE, FUNCTION or *ADDRESS
// DBG: break nofile.cpp:3
// CHECK: error: no source file matches "nofile.cpp" (files with code: errors.cpp
// DBG: break 99999
// CHECK: error: no code at or after line 99999
// DBG: break nosuchfunction
// CHECK: error: no function "nosuchfunction" in the debug information
// DBG: break *0x3
// CHECK: error: address 0x00000003 is not an instruction in .text
// DBG: x/3 space:1
// CHECK: error: unknown memory space "space" (global: word addresses, local: byte addresses)
// DBG: x/0 global:1
// CHECK: error: the count must be at least 1
// DBG: x/2q global:1
// CHECK: error: unknown format letter "q" (x, d, u or f)
// DBG: x/2 local:0x3
// CHECK: error: local address 0x00000003 is not a multiple of 4
// DBG: watch global:0xffffffff
// CHECK: error: global word 0xffffffff is outside global memory
// DBG: thread 5
// CHECK: error: no thread 5 (threads 0-0)
// DBG: delete 7
// CHECK: error: no breakpoint number 7
// DBG: step 0
// CHECK: error: the count must be at least 1
// DBG: stepi abc
// CHECK: error: the count must be a number, not "abc"
// DBG: info nothing
// CHECK: error: unknown info command "nothing"
// DBG: print
// CHECK: error: print needs an expression
// DBG: print $r99
// CHECK: error: no register $r99
// DBG: p 1 +
// CHECK: error: unexpected "+" in the expression
// DBG: down
// CHECK: error: Bottom (innermost) frame selected; you cannot go down.
// DBG: continue
// CHECK: The program faulted: fault in thread 0 (TM 0, TP 0) at pc 0x{{[0-9a-f]+}} `lw {{.*}}`: local store access out of range at local address 0x00000004
// CHECK-NEXT: deref (p=0x4) at {{.*}}errors.cpp:12
// DBG: bt
// CHECK: #0  deref (p=0x4) at {{.*}}errors.cpp:12
// CHECK-NEXT: #1  0x{{[0-9a-f]+}} in trax_main () at {{.*}}errors.cpp:16
// DBG: p *p
// CHECK: *p = <cannot read local address 0x4>
// DBG: continue
// CHECK: The program is not being run
// DBG: quit
