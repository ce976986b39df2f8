//===-- TRaXTargetMachine.h - TRaX target machine ---------------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_TRAXTARGETMACHINE_H
#define LLVM_LIB_TARGET_TRAX_TRAXTARGETMACHINE_H

#include "TRaXSubtarget.h"
#include "llvm/ADT/StringMap.h"
#include "llvm/Target/TargetMachine.h"
#include <memory>

namespace llvm {

class TRaXTargetMachine : public LLVMTargetMachine {
  std::unique_ptr<TargetLoweringObjectFile> TLOF;
  mutable StringMap<std::unique_ptr<TRaXSubtarget>> SubtargetMap;

public:
  TRaXTargetMachine(const Target &T, const Triple &TT, StringRef CPU,
                    StringRef FS, const TargetOptions &Options,
                    std::optional<Reloc::Model> RM,
                    std::optional<CodeModel::Model> CM, CodeGenOptLevel OL,
                    bool JIT);
  ~TRaXTargetMachine() override;

  const TRaXSubtarget *getSubtargetImpl(const Function &F) const override;
  const TRaXSubtarget *getSubtargetImpl() const = delete;

  TargetPassConfig *createPassConfig(PassManagerBase &PM) override;
  TargetLoweringObjectFile *getObjFileLowering() const override {
    return TLOF.get();
  }
  void registerPassBuilderCallbacks(PassBuilder &PB) override;
  void registerDefaultAliasAnalyses(AAManager &AAM) override;

  MachineFunctionInfo *
  createMachineFunctionInfo(BumpPtrAllocator &Allocator, const Function &F,
                            const TargetSubtargetInfo *STI) const override;
};

} // namespace llvm

#endif
