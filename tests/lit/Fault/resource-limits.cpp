// Programs and scenes that cannot fit the chip are refused before the run, naming the limit,
// with exit status 2 (not an allocation failure, not a fault).
// REQUIRES: trax-cc, trax-sim
// RUN: trax-cc -O1 %s -o %t.elf
// The frame buffer (16384 x 16384 x 3 words) is larger than the global memory (2^29 words):
// RUN: not trax-sim --width 16384 --height 16384 --tms 1 --tps 1 -q %t.elf 2>&1 \
// RUN:   | FileCheck %s --check-prefix=FRAME
// FRAME: trax-sim: error: frame buffer of 16384 x 16384 (805306368 words) does not fit global memory of 536870912 words (--mem-size)
// The 16 KiB table does not fit a 4 KiB local store:
// RUN: not trax-sim --local-store-size 4096 --tms 1 --tps 1 -q \
// RUN:   --model %trax_src/samples/cornell/cornell.obj \
// RUN:   --view-file %trax_src/samples/cornell/cornell.view \
// RUN:   --light-file %trax_src/samples/cornell/cornell.light %t.elf 2>&1 \
// RUN:   | FileCheck %s --check-prefix=LOCAL
// LOCAL: trax-sim: error: {{.*}}.elf: {{.*}}local store of 4096 bytes
// A scene larger than the global memory (the computed load below makes the program read
// every header slot, so the scene is built):
// RUN: not trax-sim --mem-size 1024 --width 4 --height 4 --tms 1 --tps 1 -q \
// RUN:   --model %trax_src/samples/cornell/cornell.obj \
// RUN:   --view-file %trax_src/samples/cornell/cornell.view \
// RUN:   --light-file %trax_src/samples/cornell/cornell.light %t.elf 2>&1 \
// RUN:   | FileCheck %s --check-prefix=SCENE
// SCENE: trax-sim: error: the scene needs more than 1024 words of global memory
// The exit status is 2 (input error), not 1 (the program faulted):
// RUN: sh -c 'trax-sim --width 16384 --height 16384 --tms 1 --tps 1 -q %t.elf 2>/dev/null; test $? -eq 2'
#include <trax.hpp>

const int table[4096] = {1, 2, 3};

void trax_main() { printf("%d %d\n", table[atomicinc(0) & 4095], loadi(atomicinc(0) & 7, 0)); }
