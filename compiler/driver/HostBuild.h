// `trax-cc --host`: the same sources built natively (clang++-19 as a
// subprocess) against the host runtime (libtrax_host.so: threads, atomics, the
// simulator's memory image and printf formatter), after the TRaX source rules
// have been checked in process.
#pragma once

#include "Options.h"
#include "Toolchain.h"

namespace trax::driver {

// Returns the process exit code.
int buildForHost(const Options &options, const Toolchain &toolchain);

} // namespace trax::driver
