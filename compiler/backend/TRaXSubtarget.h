//===-- TRaXSubtarget.h - TRaX subtarget ------------------------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAXSUBTARGET_H
#define LLVM_LIB_TARGET_TRAX_TRAXSUBTARGET_H

#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "TRaXFrameLowering.h"
#include "TRaXISelLowering.h"
#include "TRaXInstrInfo.h"
#include "TRaXRegisterInfo.h"
#include "llvm/CodeGen/SelectionDAGTargetInfo.h"
#include "llvm/CodeGen/TargetSubtargetInfo.h"
#include "llvm/IR/DataLayout.h"

#define GET_SUBTARGETINFO_HEADER
#include "TRaXGenSubtargetInfo.inc"

namespace llvm {
class TRaXTargetMachine;

class TRaXSubtarget : public TRaXGenSubtargetInfo {
  // Set by the generated ParseSubtargetFeatures from -mattr (+fma, +approx).
  bool HasFMA = false;
  bool HasApprox = false;

  TRaXInstrInfo InstrInfo;
  TRaXFrameLowering FrameLowering;
  TRaXTargetLowering TLInfo;
  SelectionDAGTargetInfo TSInfo;

public:
  TRaXSubtarget(const Triple &TT, StringRef CPU, StringRef FS,
                const TRaXTargetMachine &TM);

  void ParseSubtargetFeatures(StringRef CPU, StringRef TuneCPU, StringRef FS);

  bool hasFMA() const { return HasFMA; }
  bool hasApprox() const { return HasApprox; }

  const TRaXInstrInfo *getInstrInfo() const override { return &InstrInfo; }
  const TRaXFrameLowering *getFrameLowering() const override {
    return &FrameLowering;
  }
  const TRaXTargetLowering *getTargetLowering() const override { return &TLInfo; }
  const TRaXRegisterInfo *getRegisterInfo() const override {
    return &InstrInfo.getRegisterInfo();
  }
  const SelectionDAGTargetInfo *getSelectionDAGInfo() const override {
    return &TSInfo;
  }

  // In-order cores: schedule for latency before and after register allocation.
  bool enableMachineScheduler() const override { return true; }
  // Lets the schedulers use TRaXAliasAnalysis (disjoint address spaces).
  bool useAA() const override { return true; }
  bool enablePostRAScheduler() const override { return true; }
  bool enablePostRAMachineScheduler() const override { return true; }
};
} // namespace llvm

#endif
