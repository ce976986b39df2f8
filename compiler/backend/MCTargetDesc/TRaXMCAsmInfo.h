//===-- TRaXMCAsmInfo.h - TRaX assembly properties --------------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXMCASMINFO_H
#define LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXMCASMINFO_H

#include "llvm/MC/MCAsmInfoELF.h"

namespace llvm {
class Triple;

class TRaXMCAsmInfo : public MCAsmInfoELF {
  void anchor() override;

public:
  explicit TRaXMCAsmInfo(const Triple &TT);
};
} // namespace llvm

#endif
