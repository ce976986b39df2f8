// TRaX gives every thread its own copy of the program's globals (they live in
// the thread's local store) and every thread runs the global constructors. A
// --host program would share one copy between its host threads, so that a
// program that builds its scene in a global per thread races, and a global
// object's constructor runs once, outside any TRaX thread. This rewrite of the
// host IR makes the user's mutable globals thread_local and runs the module's
// global constructors at the start of each TRaX thread (runtime/host/
// HostMachine.cpp), as on TRaX.
#pragma once

#include <llvm/IR/Module.h>

namespace trax::driver {

// Returns the number of globals and constructor lists changed.
unsigned giveEachThreadItsGlobals(llvm::Module &module);

} // namespace trax::driver
