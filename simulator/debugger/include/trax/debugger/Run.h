// trax-sim's --debug entry point.
#pragma once

#include "trax/sim/Machine.h"

#include <cstdint>
#include <string>

namespace trax::debugger {

// Runs `machine` under the debugger: commands from `scriptPath` (or stdin when empty), the
// transcript and the program's output on stdout. Returns trax-sim's exit status. Throws
// std::runtime_error for a script that cannot be read or a thread that does not exist.
int runDebugSession(sim::Machine &machine, const sim::Program &program,
                    const std::string &programPath, const std::string &scriptPath,
                    uint32_t thread);

} // namespace trax::debugger
