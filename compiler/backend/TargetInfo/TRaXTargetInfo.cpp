//===-- TRaXTargetInfo.cpp - TRaX target registration ---------------------===//
//
// TRaX is not an architecture LLVM's Triple knows, so the target claims the unknown
// architecture: "trax-unknown-elf" parses to Triple::UnknownArch.
//
//===----------------------------------------------------------------------===//

#include "TargetInfo/TRaXTargetInfo.h"
#include "llvm/MC/TargetRegistry.h"

using namespace llvm;

Target &llvm::getTheTRaXTarget() {
  static Target TheTRaXTarget;
  return TheTRaXTarget;
}

extern "C" LLVM_EXTERNAL_VISIBILITY void LLVMInitializeTRaXTargetInfo() {
  RegisterTarget<Triple::UnknownArch, /*HasJIT=*/false> X(
      getTheTRaXTarget(), "trax", "TRaX (Threaded Ray eXecution)", "TRaX");
}
