// A program compiled without -g: the session says line information needs -g; address
// breakpoints, stepi, registers and memory still work; step falls back to stepi.
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -O1 %s -o %t.elf
// RUN: sed -n 's|^// DBG: ||p' %s > %t.dbg
// RUN: trax-sim --tms 1 --tps 1 -q %t.elf --debug-script %t.dbg | FileCheck %s
#include <trax.hpp>

void trax_main() { storei(7, 0, 60); }

// CHECK: trax-sim debugger: {{.*}}, 1 thread; debugging thread 0
// CHECK-NEXT: ({{.*}}: no debug information (compile with trax-cc -g))
// DBG: break nodebug.cpp:9
// CHECK: error: {{.*}}: no debug information (compile with trax-cc -g); use break *ADDRESS
// DBG: break *0x1000
// CHECK: Breakpoint 1 at 0x00001000: *0x00001000 ({{[_a-z]+}})
// DBG: run
// CHECK: Thread 0 hit Breakpoint 1, 0x00001000 in {{[_a-z]+}} `{{.*}}`
// DBG: stepi
// CHECK: (trax-db) stepi
// CHECK-NEXT: 0x00001004 in {{[_a-z]+}} `{{.*}}`
// DBG: step
// CHECK: No line information ({{.*}}); stepping by instruction.
// CHECK-NEXT: 0x00001008 in {{[_a-z]+}} `{{.*}}`
// DBG: info registers pc
// CHECK: pc 0x00001008 4104
// DBG: continue
// CHECK: [Thread 0 halted after {{[0-9]+}} instructions
// DBG: x/1d global:60
// CHECK: global:0x0000003c: 7
// DBG: quit
