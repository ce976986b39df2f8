//===-- TRaXRegistration.cpp - Register the TRaX target on load -----------===//
//
// Tools that link libTRaX.so call the LLVMInitializeTRaX* functions (as LLVM's own
// targets are initialised). Stock llc-19 only dlopen()s the library with -load, so a
// static constructor registers everything too; registering twice is harmless because
// the guard below runs the initialisers once.
//
//===----------------------------------------------------------------------===//

#include "llvm/Support/Compiler.h"
#include <mutex>

extern "C" {
void LLVMInitializeTRaXTargetInfo();
void LLVMInitializeTRaXTargetMC();
void LLVMInitializeTRaXTarget();
void LLVMInitializeTRaXAsmPrinter();
#ifdef TRAX_HAVE_ASMPARSER
void LLVMInitializeTRaXAsmParser();
#endif
#ifdef TRAX_HAVE_DISASSEMBLER
void LLVMInitializeTRaXDisassembler();
#endif

/// Registers every component of the TRaX target that this library contains.
LLVM_EXTERNAL_VISIBILITY void LLVMInitializeTRaXAll() {
  static std::once_flag Once;
  std::call_once(Once, [] {
    LLVMInitializeTRaXTargetInfo();
    LLVMInitializeTRaXTargetMC();
    LLVMInitializeTRaXTarget();
    LLVMInitializeTRaXAsmPrinter();
#ifdef TRAX_HAVE_ASMPARSER
    LLVMInitializeTRaXAsmParser();
#endif
#ifdef TRAX_HAVE_DISASSEMBLER
    LLVMInitializeTRaXDisassembler();
#endif
  });
}
}

namespace {
struct RegisterOnLoad {
  RegisterOnLoad() { LLVMInitializeTRaXAll(); }
} TheRegistration;
} // namespace
