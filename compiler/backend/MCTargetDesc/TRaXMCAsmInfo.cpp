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
  UsesELFSectionDirectiveForBSS = true;
}
