// trax-sim --profile in the functional model: the hot loop of Inputs/hot.cpp is attributed to
// its lines and functions (mix inlined into hot, hot called from trax_main), the files are
// consistent with the simulator's counts, and 1 and 2 host threads give the same files.
// REQUIRES: trax-cc, trax-sim
// RUN: rm -rf %t && mkdir -p %t
// RUN: trax-cc -g -O1 %S/Inputs/hot.cpp -o %t/hot.elf
// RUN: trax-sim %t/hot.elf --tms 1 --tps 4 --host-threads 1 --profile %t/p1.json --stats %t/s1.json > /dev/null 2> %t/summary.txt
// RUN: FileCheck %s --check-prefix=SUMMARY < %t/summary.txt
// RUN: %python %S/Inputs/check_profile.py %t/p1.json %t/s1.json | FileCheck %s --check-prefix=CONSISTENT
// RUN: FileCheck %s --check-prefix=ANNOTATED < %t/p1.json.annotated.txt
// RUN: FileCheck %s --check-prefix=FOLDED < %t/p1.json.folded
// RUN: FileCheck %s --check-prefix=JSON < %t/p1.json
// RUN: trax-sim %t/hot.elf --tms 1 --tps 4 --host-threads 2 -q --profile %t/p2.json > /dev/null
// RUN: diff %t/p1.json %t/p2.json
// RUN: diff %t/p1.json.folded %t/p2.json.folded
// RUN: diff %t/p1.json.annotated.txt %t/p2.json.annotated.txt

// 4 threads x 2000 iterations x 3 instructions in mix (line 6) and in the loop (line 11).
// SUMMARY: profile: 48128 instructions -> {{.*}}p1.json, {{.*}}p1.json.folded, {{.*}}p1.json.annotated.txt
// SUMMARY-NEXT: top functions (self instructions, total):
// SUMMARY-NEXT: 49.9%  99.8%  hot
// SUMMARY-NEXT: 49.9%  49.9%  mix
// SUMMARY: top lines (self instructions):
// SUMMARY-NEXT: 49.9% {{.*}}hot.cpp:6  mix
// SUMMARY-NEXT: 49.9% {{.*}}hot.cpp:11  hot

// CONSISTENT: profile consistent: 48128 instructions

// ANNOTATED: columns: self instructions, % of all 48128, total instructions
// ANNOTATED: == {{.*}}hot.cpp
// ANNOTATED: >> 24000  49.9% 24000 6 | return (s ^ (i * 40503)) + (s >> 3);
// ANNOTATED: >> 24000  49.9% 24000 11 | for (int i = 0; i < n; ++i)
// The call line's total holds everything it calls, the cold function stays cold.
// ANNOTATED-NEXT: 0   0.0% 24000 12 | s = mix(s, i);
// ANNOTATED: 16   0.0% 16 16 | __attribute__((noinline)) int cold
// ANNOTATED-NOT: >>
// ANNOTATED: 16   0.0% 48080 20 | printf("%d\n", cold(id) + hot(2000));

// Inline frames and the dynamic call stack, weighted by instructions.
// FOLDED: _start;trax_main;cold 16
// FOLDED: _start;trax_main;hot 24024
// FOLDED-NEXT: _start;trax_main;hot;mix 24000

// JSON: "mode": "functional"
// JSON: "weight": "instructions"
