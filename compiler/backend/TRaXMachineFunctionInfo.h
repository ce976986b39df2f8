//===-- TRaXMachineFunctionInfo.h - Per-function TRaX state -----*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAXMACHINEFUNCTIONINFO_H
#define LLVM_LIB_TARGET_TRAX_TRAXMACHINEFUNCTIONINFO_H

#include "llvm/CodeGen/MachineFunction.h"

namespace llvm {

class TRaXMachineFunctionInfo : public MachineFunctionInfo {
  /// Fixed stack object at the first variadic argument (va_start points there).
  int VarArgsFrameIndex = 0;
  /// Slot where a far jump saves the register it borrows when none is free (-1:
  /// the function is too small to need one).
  int BranchRelaxationScratchFrameIndex = -1;

public:
  TRaXMachineFunctionInfo(const Function &F, const TargetSubtargetInfo *STI) {}

  MachineFunctionInfo *
  clone(BumpPtrAllocator &Allocator, MachineFunction &DestMF,
        const DenseMap<MachineBasicBlock *, MachineBasicBlock *> &Src2DstMBB)
      const override {
    return DestMF.cloneInfo<TRaXMachineFunctionInfo>(*this);
  }

  int getVarArgsFrameIndex() const { return VarArgsFrameIndex; }
  void setVarArgsFrameIndex(int FI) { VarArgsFrameIndex = FI; }
  int getBranchRelaxationScratchFrameIndex() const {
    return BranchRelaxationScratchFrameIndex;
  }
  void setBranchRelaxationScratchFrameIndex(int FI) {
    BranchRelaxationScratchFrameIndex = FI;
  }
};

} // namespace llvm

#endif
