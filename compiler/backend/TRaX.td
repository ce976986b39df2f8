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

// Also an assembler predicate: trax-as rejects fmadd & co. unless -mattr=+fma, like the
// code generator (every instruction with a `feature` in docs/isa.csv gets Has<Feature>).
def HasFma : Predicate<"Subtarget->hasFMA()">,
             AssemblerPredicate<(all_of FeatureFMA), "fma">;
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

// The parser matches register names itself (both r<n> and software names); the
// generated header is used only for the feature bits of AssemblerPredicates.
def TRaXAsmParser : AsmParser {
  let ShouldEmitMatchRegisterName = 0;
}

def TRaX : Target {
  let InstructionSet = TRaXInstrInfo;
  let AssemblyParsers = [TRaXAsmParser];
  let AssemblyWriters = [TRaXAsmWriter];
  let AllowRegisterRenaming = 1;
}
