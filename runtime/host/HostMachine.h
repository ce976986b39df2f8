// The state of a --host run: the simulated chip's threads mapped onto host
// threads.
#pragma once

#include <cstdint>
#include <string>

namespace trax::host {

struct MachineOptions {
  int tms = 32;   // TMs (trax-sim --tms)
  int tps = 32;   // thread processors per TM (trax-sim --tps)
  int numL2s = 1; // L2 caches; TMs split evenly among them (trax-sim --num-l2s)
  int numGlobals = 8; // global registers / semaphores
  uint64_t seed = 0;  // trax_rand seed (trax-sim --seed)
};

// Runs `entry` once on every simulated thread (tms * tps host threads, all
// alive at once so that barriers work), then flushes the threads' output in
// thread-id order.
void runThreads(const MachineOptions &options, void (*entry)());

} // namespace trax::host
