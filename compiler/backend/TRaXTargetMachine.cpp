//===-- TRaXTargetMachine.cpp - TRaX target machine -----------------------===//

#include "TRaXTargetMachine.h"
#include "TRaX.h"
#include "TRaXAliasAnalysis.h"
#include "TRaXMachineFunctionInfo.h"
#include "TargetInfo/TRaXTargetInfo.h"
#include "llvm/CodeGen/Passes.h"
#include "llvm/CodeGen/TargetLoweringObjectFileImpl.h"
#include "llvm/CodeGen/TargetPassConfig.h"
#include "llvm/IR/Function.h"
#include "llvm/MC/TargetRegistry.h"
#include "llvm/Passes/PassBuilder.h"

using namespace llvm;

// Identical to riscv32's: the front end emits riscv32 IR and retargets it.
static const char *const TRaXDataLayout = "e-m:e-p:32:32-i64:64-n32-S128";

TRaXTargetMachine::TRaXTargetMachine(const Target &T, const Triple &TT,
                                     StringRef CPU, StringRef FS,
                                     const TargetOptions &Options,
                                     std::optional<Reloc::Model> RM,
                                     std::optional<CodeModel::Model> CM,
                                     CodeGenOptLevel OL, bool JIT)
    : LLVMTargetMachine(T, TRaXDataLayout, TT, CPU, FS, Options,
                        RM.value_or(Reloc::Static),
                        getEffectiveCodeModel(CM, CodeModel::Small), OL),
      TLOF(std::make_unique<TargetLoweringObjectFileELF>()) {
  initAsmInfo();
}

TRaXTargetMachine::~TRaXTargetMachine() = default;

const TRaXSubtarget *
TRaXTargetMachine::getSubtargetImpl(const Function &F) const {
  Attribute CPUAttr = F.getFnAttribute("target-cpu");
  Attribute FSAttr = F.getFnAttribute("target-features");
  std::string CPU =
      CPUAttr.isValid() ? CPUAttr.getValueAsString().str() : TargetCPU;
  std::string FS = FSAttr.isValid() ? FSAttr.getValueAsString().str() : TargetFS;
  auto &I = SubtargetMap[CPU + FS];
  if (!I) {
    // The subtarget's features are reset from the function's attributes.
    resetTargetOptions(F);
    I = std::make_unique<TRaXSubtarget>(TargetTriple, CPU, FS, *this);
  }
  return I.get();
}

MachineFunctionInfo *TRaXTargetMachine::createMachineFunctionInfo(
    BumpPtrAllocator &Allocator, const Function &F,
    const TargetSubtargetInfo *STI) const {
  return TRaXMachineFunctionInfo::create<TRaXMachineFunctionInfo>(Allocator, F,
                                                                  STI);
}

void TRaXTargetMachine::registerPassBuilderCallbacks(PassBuilder &PB) {
  PB.registerAnalysisRegistrationCallback([](FunctionAnalysisManager &FAM) {
    FAM.registerPass([] { return TRaXAA(); });
  });
  PB.registerParseAACallback([](StringRef Name, AAManager &AAM) {
    if (Name != "trax-aa")
      return false;
    AAM.registerFunctionAnalysis<TRaXAA>();
    return true;
  });
}

void TRaXTargetMachine::registerDefaultAliasAnalyses(AAManager &AAM) {
  AAM.registerFunctionAnalysis<TRaXAA>();
}

namespace {
class TRaXPassConfig : public TargetPassConfig {
public:
  TRaXPassConfig(TRaXTargetMachine &TM, PassManagerBase &PM)
      : TargetPassConfig(TM, PM) {}

  TRaXTargetMachine &getTRaXTargetMachine() const {
    return getTM<TRaXTargetMachine>();
  }

  void addIRPasses() override {
    addPass(createTRaXExternalAAWrapperPass());
    addPass(createTRaXInlineAsmCheckPass(getTRaXTargetMachine()));
    TargetPassConfig::addIRPasses();
  }

  bool addInstSelector() override {
    addPass(createTRaXISelDag(getTRaXTargetMachine(), getOptLevel()));
    return false;
  }

  // Values of outer loops out of register-starved inner loops, before the
  // allocator (TRaXSplitAroundLoops.cpp).
  void addPreRegAlloc() override {
    if (getOptLevel() != CodeGenOptLevel::None)
      addPass(createTRaXSplitAroundLoopsPass());
  }

  // Conditional branches reach +-8K instructions: farther ones become an inverted
  // branch over a jal (+-512K), farther jumps lui/addi/jalr.
  void addPreEmitPass() override { addPass(&BranchRelaxationPassID); }
};
} // namespace

TargetPassConfig *TRaXTargetMachine::createPassConfig(PassManagerBase &PM) {
  return new TRaXPassConfig(*this, PM);
}

extern "C" LLVM_EXTERNAL_VISIBILITY void LLVMInitializeTRaXTarget() {
  RegisterTargetMachine<TRaXTargetMachine> X(getTheTRaXTarget());
}
