// One `trax-sim --profile FILE` run: checks FILE is writable before the
// simulation, hands the simulator an observer, then writes the files and prints
// the summary.
#pragma once

#include "trax/profile/Collector.h"
#include "trax/profile/Profile.h"
#include "trax/sim/Program.h"

#include <memory>
#include <string>

namespace trax::profile {

class Session {
public:
  // Throws ProfileError when FILE, FILE.folded or FILE.annotated.txt cannot be
  // written. `timed`: the cycle-level model will run the program.
  Session(std::string file, std::string programPath,
          const sim::Program &program, bool fma, bool timed);

  sim::InstructionObserver &observer() { return collector_; }

  // After the run (also after a fault: the profile covers what ran). Writes the
  // files and, unless `quiet`, the summary on stderr. Throws ProfileError.
  Profile finish(const StallTable &stalls = {}, uint64_t chipCycles = 0,
                 bool quiet = false);

private:
  std::string file_, programPath_;
  uint32_t textBase_, textWords_;
  Collector collector_;
};

} // namespace trax::profile
