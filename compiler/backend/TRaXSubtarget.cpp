//===-- TRaXSubtarget.cpp - TRaX subtarget --------------------------------===//

#include "TRaXSubtarget.h"
#include "TRaXTargetMachine.h"

using namespace llvm;

#define DEBUG_TYPE "trax-subtarget"

#define GET_SUBTARGETINFO_TARGET_DESC
#define GET_SUBTARGETINFO_CTOR
#include "TRaXGenSubtargetInfo.inc"

static StringRef defaultCPU(StringRef CPU) { return CPU.empty() ? "generic" : CPU; }

TRaXSubtarget::TRaXSubtarget(const Triple &TT, StringRef CPU, StringRef FS,
                             const TRaXTargetMachine &TM)
    : TRaXGenSubtargetInfo(TT, defaultCPU(CPU), defaultCPU(CPU), FS),
      InstrInfo(*this), FrameLowering(*this),
      TLInfo(TM, (ParseSubtargetFeatures(defaultCPU(CPU), defaultCPU(CPU), FS),
                  *this)) {}
