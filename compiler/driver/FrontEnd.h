// Runs the clang 19 front end in process on one source file and returns its
// LLVM module (riscv32 IR, not yet retargeted), with TRaX's source rules
// checked on the AST.
#pragma once

#include "Options.h"

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include <memory>
#include <string>

namespace trax::driver {

struct Toolchain; // where the runtime lives (Toolchain.h)

// What the source checks learned about a translation unit.
struct SourceFacts {
  bool definesTraxMain = false;
  bool hadErrors = false;
};

// Returns null (and sets facts.hadErrors) after printing diagnostics when the
// source has errors. With `syntaxOnly` only the checks run and the result is
// always null.
std::unique_ptr<llvm::Module>
compileSource(const Options &options, const Toolchain &toolchain,
              const std::string &path, llvm::LLVMContext &context,
              SourceFacts &facts, bool syntaxOnly);

} // namespace trax::driver
