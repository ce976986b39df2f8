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
// Simulated memories larger than the host's memory (or --host-memory): the sizes and the
// options behind them. Absurd sizes: 16 GiB of global memory and 64 GiB of local stores (on a
// host with less than 80 GiB of memory):
// RUN: not trax-sim --mem-size 4294967296 --tms 4096 --tps 16 --local-store-size 1048576 -q \
// RUN:   %t.elf 2>&1 | FileCheck %s --check-prefix=HOST
// HOST: trax-sim: error: the simulated memories would take 80.0 GiB of host memory, more than the host's {{.*}} ({{physical memory|cgroup limit.*}}): global memory (--mem-size 4294967296 words x 4 bytes) 16.0 GiB, local stores (--tms 4096 x --tps 16 x --local-store-size 1048576 bytes) 64.0 GiB, thread states
// The default chip (2 GiB of global memory) on a host that allows 1 GiB:
// RUN: not trax-sim --host-memory 1GiB --tms 1 --tps 1 -q %t.elf 2>&1 \
// RUN:   | FileCheck %s --check-prefix=HOSTLIMIT
// HOSTLIMIT: trax-sim: error: the simulated memories would take 2.0 GiB of host memory, more than the host's 1.0 GiB (--host-memory): global memory (--mem-size 536870912 words x 4 bytes) 2.0 GiB,
// The timing model's tables count too: a 2^30-word L1 per TM is 1 GiB of tags each.
// RUN: printf 'L1 1 1073741824 4 4\n' > %t.config
// RUN: not trax-sim --timing --config-file %t.config --tms 8 --tps 1 --mem-size 1048576 \
// RUN:   --model %trax_src/samples/cornell/cornell.obj \
// RUN:   --view-file %trax_src/samples/cornell/cornell.view \
// RUN:   --light-file %trax_src/samples/cornell/cornell.light \
// RUN:   --host-memory 4GiB --width 1 --height 1 -q %t.elf 2>&1 | FileCheck %s --check-prefix=TABLES
// TABLES: trax-sim: error: the simulated memories would take 8.0 GiB {{.*}} (--host-memory): {{.*}}, L1 tags (--tms 8 x 67108864 lines of the configuration's L1) 8.0 GiB,
// The exit status is 2 (input error), not 1 (the program faulted):
// RUN: sh -c 'trax-sim --host-memory 1GiB --tms 1 --tps 1 -q %t.elf 2>/dev/null; test $? -eq 2'

// RUN: sh -c 'trax-sim --width 16384 --height 16384 --tms 1 --tps 1 -q %t.elf 2>/dev/null; test $? -eq 2'
#include <trax.hpp>

const int table[4096] = {1, 2, 3};

void trax_main() { printf("%d %d\n", table[atomicinc(0) & 4095], loadi(atomicinc(0) & 7, 0)); }
