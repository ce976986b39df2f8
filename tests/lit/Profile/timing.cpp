// trax-sim --profile --timing: cycles and stall causes of the hot loop land on its lines;
// the thread-cycles add up to the statistics' (TMs x TPs x cycles - halted), each pc's cycles
// equal the timing engine's issues + stalls there, and 1 and 2 host threads agree.
// REQUIRES: trax-cc, trax-sim
// RUN: rm -rf %t && mkdir -p %t
// RUN: trax-cc -g -O1 %S/Inputs/hot.cpp -o %t/hot.elf
// RUN: trax-sim %t/hot.elf --timing --tms 2 --tps 2 --host-threads 1 --profile %t/p1.json --stats %t/s1.json > /dev/null 2> %t/summary.txt
// RUN: FileCheck %s --check-prefix=SUMMARY < %t/summary.txt
// RUN: %python %S/Inputs/check_profile.py %t/p1.json %t/s1.json --timing --hot-loop | FileCheck %s --check-prefix=CONSISTENT
// RUN: FileCheck %s --check-prefix=ANNOTATED < %t/p1.json.annotated.txt
// RUN: FileCheck %s --check-prefix=JSON < %t/p1.json
// RUN: trax-sim %t/hot.elf --timing --tms 2 --tps 2 --host-threads 2 -q --profile %t/p2.json > /dev/null
// RUN: diff %t/p1.json %t/p2.json
// RUN: diff %t/p1.json.folded %t/p2.json.folded
// RUN: diff %t/p1.json.annotated.txt %t/p2.json.annotated.txt

// SUMMARY: profile: {{[0-9]+}} thread-cycles ({{[0-9]+}} instructions) -> {{.*}}p1.json
// SUMMARY-NEXT: thread-cycles: {{.*}}% issue, {{.*}}% dependence, {{.*}}% memory, {{.*}}% l1-bank, {{.*}}% unit, {{.*}}% fetch, {{.*}}% sync
// SUMMARY-NEXT: top functions (self cycles, total):
// SUMMARY-NEXT: {{[0-9.]+}}%  99.{{[0-9]}}%  hot
// SUMMARY-NEXT: mix
// SUMMARY: top lines (self cycles):
// SUMMARY-NEXT: {{.*}}hot.cpp:{{6|11}}
// SUMMARY-NEXT: {{.*}}hot.cpp:{{6|11}}

// CONSISTENT: profile consistent: {{[0-9]+}} cycles, 9 folded stacks

// ANNOTATED: columns: self cycles, % of all {{[0-9]+}} thread-cycles, total cycles, self instructions, self stall cycles
// ANNOTATED: >> {{ *[0-9]+ +[0-9.]+% +[0-9]+ +[0-9]+ +[1-9][0-9]*}} 6 | return
// ANNOTATED: >> {{ *[0-9]+ +[0-9.]+% +[0-9]+ +[0-9]+ +[1-9][0-9]*}} 11 | for

// JSON: "mode": "timing"
// JSON: "stall_causes": [
// JSON-NEXT: "dependence",
// JSON: "weight": "cycles"
