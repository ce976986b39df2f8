// The clang CompilerInvocation that FrontEnd.cpp builds for a source, captured
// while that front end runs, so that -E and -save-temps preprocess with exactly
// the TRaX include environment and flags of the real compile (no second copy of
// FrontEnd.cpp's argument list to drift from it). The capture is a clang
// plugin registered in trax-cc itself and added with -Xclang -add-plugin.
#pragma once

#include <clang/Frontend/CompilerInvocation.h>
#include <llvm/Support/MemoryBuffer.h>

#include <memory>
#include <string>
#include <vector>

namespace trax::driver {

struct CapturedInvocation {
  std::shared_ptr<clang::CompilerInvocation> invocation;
  // The main file as the front end read it: standard input cannot be read a
  // second time.
  std::unique_ptr<llvm::MemoryBuffer> mainFile;
};

// Front-end arguments that make the next front-end run record its invocation.
// With `silenceFrontEnd` that run reports nothing after the capture (-E runs a
// front end only to learn its invocation; its diagnostics are not -E's).
std::vector<std::string> invocationCaptureArgs(bool silenceFrontEnd);

// The invocation recorded since invocationCaptureArgs, or null when the front
// end stopped before it was built (its errors are already reported).
std::unique_ptr<CapturedInvocation> takeCapturedInvocation();

} // namespace trax::driver
