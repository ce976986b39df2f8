//===-- TRaXTargetInfo.h - TRaX target registration -------------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TARGETINFO_TRAXTARGETINFO_H
#define LLVM_LIB_TARGET_TRAX_TARGETINFO_TRAXTARGETINFO_H

namespace llvm {
class Target;
Target &getTheTRaXTarget();
} // namespace llvm

#endif
