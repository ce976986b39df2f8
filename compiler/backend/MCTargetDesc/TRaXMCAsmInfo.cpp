//===-- TRaXMCAsmInfo.cpp - TRaX assembly properties ----------------------===//

#include "MCTargetDesc/TRaXMCAsmInfo.h"

using namespace llvm;

void TRaXMCAsmInfo::anchor() {}

TRaXMCAsmInfo::TRaXMCAsmInfo(const Triple &TT) {
  CodePointerSize = 4;
  CalleeSaveStackSlotSize = 4;
  IsLittleEndian = true;
  // docs/isa.md: `#` and `//` start comments.
  CommentString = "#";
  AlignmentIsInBytes = false;
  SupportsDebugInformation = true;
  MinInstAlignment = 4;
  ExceptionsType = ExceptionHandling::None;
  // No exceptions, but CFI for debuggers: with -g the prologue's CFI goes to .debug_frame.
  UsesCFIWithoutEH = true;
  UsesELFSectionDirectiveForBSS = true;
}
