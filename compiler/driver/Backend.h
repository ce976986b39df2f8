// The TRaX TargetMachine, from the backend library (libTRaX.so) loaded at run
// time the way `llc -load` loads it: trax-cc then builds and runs (front end,
// IR output, --host) even where the backend is not built, and the backend and
// driver link against the same LLVM.
#pragma once

#include "Options.h"
#include "Toolchain.h"

#include <llvm/IR/Module.h>
#include <llvm/Target/TargetMachine.h>

#include <memory>
#include <string>

namespace trax::driver {

// Null (with `error` set) when the backend cannot be loaded.
std::unique_ptr<llvm::TargetMachine>
createTraxTargetMachine(const Options &options, const Toolchain &toolchain,
                        std::string &error);

// Writes assembly or an ELF object for `module`; false (with `error`) on
// failure.
bool emitMachineCode(llvm::Module &module, llvm::TargetMachine &machine,
                     bool assembly, const std::string &path,
                     std::string &error);

} // namespace trax::driver
