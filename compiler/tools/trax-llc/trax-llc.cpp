//===-- trax-llc.cpp - LLVM IR to TRaX assembly or objects ----------------===//
//
// A small llc over the TRaX TargetMachine:
//   trax-llc [-O0..3] [-mattr=+fma,+approx] [-filetype=asm|obj] in.ll -o out
// With -opt-ir it first runs LLVM's -O<n> IR pipeline with the TRaX target's
// TargetMachine (so the optimiser sees TRaX's address spaces and cost model), and
// -emit-ir writes that IR instead of code. Errors name the input (file:line:col
// for IR) and exit non-zero.
//
//===----------------------------------------------------------------------===//

#include "../common/TargetFlags.h"
#include "llvm/Analysis/TargetLibraryInfo.h"
#include "llvm/Bitcode/BitcodeWriter.h"
#include "llvm/CodeGen/CommandFlags.h"
#include "llvm/IR/DiagnosticInfo.h"
#include "llvm/IR/DiagnosticPrinter.h"
#include "llvm/IR/LLVMContext.h"
#include "llvm/IR/LLVMRemarkStreamer.h"
#include "llvm/IR/LegacyPassManager.h"
#include "llvm/IR/Module.h"
#include "llvm/IR/Verifier.h"
#include "llvm/IRReader/IRReader.h"
#include "llvm/MC/TargetRegistry.h"
#include "llvm/Passes/PassBuilder.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Support/CrashRecoveryContext.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/InitLLVM.h"
#include "llvm/Support/SourceMgr.h"
#include "llvm/Support/ToolOutputFile.h"
#include "llvm/Support/WithColor.h"
#include "llvm/Target/TargetMachine.h"
#include "llvm/TargetParser/Triple.h"
#include <cstdlib>
#include <memory>
#include <optional>

using namespace llvm;

extern "C" void LLVMInitializeTRaXAll();

static codegen::RegisterCodeGenFlags CGF;

static cl::opt<std::string> InputFilename(cl::Positional,
                                          cl::desc("<input .ll or .bc>"),
                                          cl::init("-"));
static cl::opt<std::string> OutputFilename("o", cl::desc("Output file"),
                                           cl::value_desc("filename"),
                                           cl::init("-"));
static cl::opt<char> OptLevel("O",
                              cl::desc("Optimization level: -O0, -O1, -O2 or -O3 "
                                       "(default -O2)"),
                              cl::Prefix, cl::init('2'));
static cl::opt<bool> RunIROpt(
    "opt-ir", cl::desc("Run LLVM's -O<n> IR pipeline with the TRaX target first"));
static cl::opt<bool> EmitIR("emit-ir",
                            cl::desc("Write the (optimised) IR as text, not code"));

static cl::opt<std::string>
    RemarksFilename("pass-remarks-output",
                    cl::desc("Write optimization remarks (YAML) to this file"),
                    cl::value_desc("filename"));
static cl::opt<std::string>
    RemarksPasses("pass-remarks-filter",
                  cl::desc("Only record remarks of passes matching this regex"),
                  cl::value_desc("regex"));

static const char *const TRaXTriple = "trax-unknown-elf";
static const char *const TRaXDataLayout = "e-m:e-p:32:32-i64:64-n32-S128";

namespace {
/// Prints diagnostics like llc and remembers whether any was an error.
struct TRaXDiagnosticHandler : public DiagnosticHandler {
  bool HasError = false;
  bool handleDiagnostics(const DiagnosticInfo &DI) override {
    if (DI.getSeverity() == DS_Error)
      HasError = true;
    if (DI.getSeverity() == DS_Remark || DI.getSeverity() == DS_Note)
      return true;
    DiagnosticPrinterRawOStream DP(errs());
    errs() << "trax-llc: " << LLVMContext::getDiagnosticMessagePrefix(DI.getSeverity())
           << ": ";
    DI.print(DP);
    errs() << "\n";
    return true;
  }
};
} // namespace

static int fail(const Twine &Msg) {
  WithColor::error(errs(), "trax-llc") << Msg << "\n";
  return 1;
}

int main(int argc, char **argv) {
  InitLLVM X(argc, argv);
  LLVMInitializeTRaXAll();
  cl::ParseCommandLineOptions(argc, argv, "TRaX static compiler\n");

  std::optional<CodeGenOptLevel> OL = CodeGenOpt::parseLevel(OptLevel);
  if (!OL)
    return fail(Twine("invalid optimization level -O") + Twine(OptLevel.getValue()));

  LLVMContext Context;
  auto Handler = std::make_unique<TRaXDiagnosticHandler>();
  TRaXDiagnosticHandler *Diags = Handler.get();
  Context.setDiagnosticHandler(std::move(Handler));

  Expected<std::unique_ptr<ToolOutputFile>> RemarksFile =
      setupLLVMOptimizationRemarks(Context, RemarksFilename, RemarksPasses,
                                   "yaml", /*RemarksWithHotness=*/false);
  if (Error E = RemarksFile.takeError())
    return fail(toString(std::move(E)));

  SMDiagnostic Err;
  std::unique_ptr<Module> M;
  // LLVM's bitcode reader can crash on corrupt bitcode (llvm-dis-19 and llc-19
  // do too): recover, name the file and stop without touching the half-read
  // module's state.
  CrashRecoveryContext::Enable();
  CrashRecoveryContext Recovery;
  if (!Recovery.RunSafely(
          [&] { M = parseIRFile(InputFilename, Err, Context); })) {
    fail(InputFilename +
         ": malformed bitcode (the LLVM bitcode reader crashed)");
    std::_Exit(1);
  }
  CrashRecoveryContext::Disable();
  if (!M) {
    Err.print("trax-llc", errs());
    return 1;
  }
  if (verifyModule(*M, &errs()))
    return fail(InputFilename + ": the IR is not valid (see above)");

  // Modules from the front end already say trax; hand-written ones may say nothing.
  Triple TT(M->getTargetTriple().empty() ? TRaXTriple : M->getTargetTriple());
  if (TT.getArch() != Triple::UnknownArch)
    return fail(InputFilename + ": target triple '" + TT.str() +
                "' is not TRaX (expected " + TRaXTriple + ")");
  M->setTargetTriple(TT.str());
  if (M->getDataLayoutStr().empty())
    M->setDataLayout(TRaXDataLayout);
  else if (M->getDataLayoutStr() != TRaXDataLayout)
    return fail(InputFilename + ": data layout '" + M->getDataLayoutStr() +
                "' is not TRaX's '" + TRaXDataLayout + "'");

  std::string Error;
  const Target *T = TargetRegistry::lookupTarget(TT.str(), Error);
  if (!T)
    return fail(Error);
  if (auto Bad = trax::tools::checkTargetFlags(*T, TT.str(), codegen::getMCPU(),
                                               codegen::getFeaturesStr()))
    return fail(*Bad);
  TargetOptions Options = codegen::InitTargetOptionsFromCodeGenFlags(TT);
  // Comments on spills, reloads and loops in the assembly, as llc writes them.
  Options.MCOptions.AsmVerbose = true;
  std::unique_ptr<TargetMachine> TM(T->createTargetMachine(
      TT.str(), codegen::getCPUStr(), codegen::getFeaturesStr(), Options,
      codegen::getExplicitRelocModel(), codegen::getExplicitCodeModel(), *OL));
  if (!TM)
    return fail("cannot create the TRaX target machine");
  codegen::setFunctionAttributes(codegen::getCPUStr(), codegen::getFeaturesStr(),
                                 *M);

  if (RunIROpt) {
    LoopAnalysisManager LAM;
    FunctionAnalysisManager FAM;
    CGSCCAnalysisManager CGAM;
    ModuleAnalysisManager MAM;
    PassBuilder PB(TM.get());
    PB.registerModuleAnalyses(MAM);
    PB.registerCGSCCAnalyses(CGAM);
    PB.registerFunctionAnalyses(FAM);
    PB.registerLoopAnalyses(LAM);
    PB.crossRegisterProxies(LAM, FAM, CGAM, MAM);
    OptimizationLevel Level = *OL == CodeGenOptLevel::None ? OptimizationLevel::O0
                              : *OL == CodeGenOptLevel::Less
                                  ? OptimizationLevel::O1
                              : *OL == CodeGenOptLevel::Aggressive
                                  ? OptimizationLevel::O3
                                  : OptimizationLevel::O2;
    ModulePassManager MPM = Level == OptimizationLevel::O0
                                ? PB.buildO0DefaultPipeline(Level)
                                : PB.buildPerModuleDefaultPipeline(Level);
    MPM.run(*M, MAM);
  }

  CodeGenFileType FileType = codegen::getFileType();
  std::error_code EC;
  sys::fs::OpenFlags Flags = (EmitIR || FileType == CodeGenFileType::AssemblyFile)
                                 ? sys::fs::OF_Text
                                 : sys::fs::OF_None;
  auto Out = std::make_unique<ToolOutputFile>(OutputFilename, EC, Flags);
  if (EC)
    return fail(OutputFilename + ": " + EC.message());

  if (EmitIR) {
    M->print(Out->os(), nullptr);
  } else {
    legacy::PassManager PM;
    TargetLibraryInfoImpl TLII(TT);
    PM.add(new TargetLibraryInfoWrapperPass(TLII));
    if (TM->addPassesToEmitFile(PM, Out->os(), nullptr, FileType))
      return fail("the TRaX target cannot emit this file type");
    PM.run(*M);
  }
  if (Diags->HasError)
    return 1;
  Out->keep();
  if (*RemarksFile)
    (*RemarksFile)->keep();
  return 0;
}
