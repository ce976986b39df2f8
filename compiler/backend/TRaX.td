//===-- TRaX.td - Describe the TRaX target machine ---------*- tablegen -*-===//
//
// Top level of the TRaX (Threaded Ray eXecution) backend description.
// The instruction definitions are generated from docs/isa.csv (TRaXGenInstrDefs.td).
//
//===----------------------------------------------------------------------===//

include "llvm/Target/Target.td"

//===----------------------------------------------------------------------===//
// Subtarget features
//===----------------------------------------------------------------------===//

def FeatureFMA : SubtargetFeature<"fma", "HasFMA", "true",
    "Fused multiply-add instructions (fmadd, fmsub, fnmadd, fnmsub)">;
def FeatureApprox : SubtargetFeature<"approx", "HasApprox", "true",
    "Select the approximate frcpa/frsqrta/fdiva for afn/arcp fast-math">;

def HasFma : Predicate<"Subtarget->hasFMA()">;
def HasApprox : Predicate<"Subtarget->hasApprox()">;
def NoApprox : Predicate<"!Subtarget->hasApprox()">;

include "TRaXRegisterInfo.td"
include "TRaXCallingConv.td"
include "TRaXInstrFormats.td"
include "TRaXInstrInfo.td"
include "TRaXSchedule.td"

def TRaXInstrInfo : InstrInfo;

def : ProcessorModel<"generic", TRaXModel, []>;
def : ProcessorModel<"trax", TRaXModel, []>;

def TRaXAsmWriter : AsmWriter {
  int PassSubtarget = 1;
}

def TRaX : Target {
  let InstructionSet = TRaXInstrInfo;
  let AssemblyWriters = [TRaXAsmWriter];
  let AllowRegisterRenaming = 1;
}
