// A program without -g is profiled by its ELF function symbols, with a note that line data
// needs -g; bad --profile paths (and --profile with --debug) are clear errors before the run.
// REQUIRES: trax-cc, trax-sim
// RUN: rm -rf %t && mkdir -p %t
// RUN: trax-cc -O1 %S/Inputs/hot.cpp -o %t/hot.elf
// RUN: trax-sim %t/hot.elf --tms 1 --tps 4 --profile %t/p.json --stats %t/s.json > /dev/null 2> %t/summary.txt
// RUN: FileCheck %s < %t/summary.txt
// RUN: %python %S/Inputs/check_profile.py %t/p.json %t/s.json
// RUN: FileCheck %s --check-prefix=FOLDED < %t/p.json.folded
// RUN: FileCheck %s --check-prefix=ANNOTATED < %t/p.json.annotated.txt
// RUN: not trax-sim %t/hot.elf --profile %t/missing-dir/p.json 2>&1 | FileCheck %s --check-prefix=BADPATH
// RUN: not trax-sim %t/hot.elf --profile %t 2>&1 | FileCheck %s --check-prefix=DIRECTORY
// RUN: not trax-sim %t/hot.elf --profile "" 2>&1 | FileCheck %s --check-prefix=EMPTY
// RUN: not trax-sim %t/hot.elf --profile %t/d.json --debug < /dev/null 2>&1 | FileCheck %s --check-prefix=DEBUG

// CHECK: profile: {{[0-9]+}} instructions
// CHECK-NEXT: note: {{.*}}hot.elf: no debug information (compile with trax-cc -g); functions come from the ELF symbols
// CHECK-NEXT: top functions (self instructions, total):
// CHECK-NEXT: {{9[0-9].[0-9]}}%  {{9[0-9].[0-9]}}%  hot(int)
// CHECK-NOT: top lines

// mix() was inlined and has no symbol: its instructions are hot's.
// FOLDED: _start;cold(int) {{[0-9]+$}}
// FOLDED-NEXT: _start;hot(int) {{[0-9]+$}}

// ANNOTATED: # {{.*}}no debug information (compile with trax-cc -g)

// BADPATH: trax-sim: error: {{.*}}missing-dir/p.json: cannot write the profile (No such file or directory)
// DIRECTORY: trax-sim: error: {{.*}}: cannot write the profile (Is a directory)
// EMPTY: trax-sim: error: {{.*}}--profile needs a file name
// DEBUG: trax-sim: error: --profile and --debug cannot be combined
