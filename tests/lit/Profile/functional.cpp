// trax-sim --profile in the functional model: the hot loop of Inputs/hot.cpp is attributed to
// its lines and functions (mix inlined into hot, hot called from trax_main), the files are
// consistent with the simulator's counts, and 1 and 2 host threads (and a small quantum)
// give the same files.
// REQUIRES: trax-cc, trax-sim
// RUN: rm -rf %t && mkdir -p %t
// RUN: trax-cc -g -O1 %S/Inputs/hot.cpp -o %t/hot.elf
// RUN: llvm-dwarfdump --debug-info %t/hot.elf 2> /dev/null | FileCheck %s --check-prefix=DWARF5
// RUN: trax-sim %t/hot.elf --tms 1 --tps 4 --host-threads 1 --profile %t/p1.json --stats %t/s1.json > /dev/null 2> %t/summary.txt
// RUN: FileCheck %s --check-prefix=SUMMARY < %t/summary.txt
// RUN: %python %S/Inputs/check_profile.py %t/p1.json %t/s1.json --hot-loop | FileCheck %s --check-prefix=CONSISTENT
// RUN: FileCheck %s --check-prefix=ANNOTATED < %t/p1.json.annotated.txt
// RUN: FileCheck %s --check-prefix=FOLDED < %t/p1.json.folded
// RUN: FileCheck %s --check-prefix=JSON < %t/p1.json
// RUN: trax-sim %t/hot.elf --tms 1 --tps 4 --host-threads 2 -q --profile %t/p2.json > /dev/null
// RUN: diff %t/p1.json %t/p2.json
// RUN: diff %t/p1.json.folded %t/p2.json.folded
// RUN: diff %t/p1.json.annotated.txt %t/p2.json.annotated.txt
// RUN: trax-sim %t/hot.elf --tms 1 --tps 4 --quantum 7 -q --profile %t/q.json > /dev/null
// RUN: diff %t/p1.json %t/q.json
// RUN: diff %t/p1.json.folded %t/q.json.folded

// 4 threads x 2000 iterations in mix (line 6) and the loop (line 11): exact counts depend on
// the code generator, the shares do not (check_profile.py --hot-loop checks them too).
// SUMMARY: profile: {{[0-9]+}} instructions -> {{.*}}p1.json, {{.*}}p1.json.folded, {{.*}}p1.json.annotated.txt
// SUMMARY-NEXT: top functions (self instructions, total):
// SUMMARY-NEXT: {{[0-9.]+}}%  99.{{[0-9]}}%  {{hot|mix}}
// SUMMARY-NEXT: {{[0-9.]+}}%  {{[0-9.]+}}%  {{hot|mix}}
// SUMMARY: top lines (self instructions):
// SUMMARY-NEXT: {{.*}}hot.cpp:{{6  mix|11  hot}}
// SUMMARY-NEXT: {{.*}}hot.cpp:{{6  mix|11  hot}}

// CONSISTENT: profile consistent: {{[0-9]+}} instructions

// ANNOTATED: columns: self instructions, % of all {{[0-9]+}}, total instructions
// ANNOTATED: == {{.*}}hot.cpp
// ANNOTATED: >> {{ *[0-9]+ +[0-9.]+% +[0-9]+}} 6 | return (s ^ (i * 40503)) + (s >> 3);
// ANNOTATED: >> {{ *[0-9]+ +[0-9.]+% +[0-9]+}} 11 | for (int i = 0; i < n; ++i)
// The call line's total holds everything it calls, the cold function stays cold.
// ANNOTATED-NEXT: {{^ +}}0   0.0% {{ *[1-9][0-9]*}} 12 | s = mix(s, i);
// ANNOTATED: {{^ +[0-9]+   0.0% +[0-9]+}} 16 | __attribute__((noinline)) int cold
// ANNOTATED-NOT: >>
// ANNOTATED: {{^ +[0-9]+   0.0% +[0-9]+}} 20 | printf("%d\n", cold(id) + hot(2000));

// Inline frames and the dynamic call stack, weighted by instructions.
// FOLDED: _start;trax_main;cold {{[0-9]+$}}
// FOLDED: _start;trax_main;hot {{[0-9]+$}}
// FOLDED-NEXT: _start;trax_main;hot;mix {{[0-9]+$}}

// The profiler reads what trax-cc -g emits: DWARF 5.
// DWARF5: Compile Unit: {{.*}}version = 0x0005

// JSON: "mode": "functional"
// JSON: "weight": "instructions"
