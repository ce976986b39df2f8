// trax-as: assembles TRaX assembly (docs/isa.md "Assembly syntax") into an
// ELF32 relocatable object, or echoes it as canonical assembly with each
// instruction's encoding
// (--show-encoding), using the TRaX LLVM backend's MC layer. Errors are
// reported as file:line:col with the offending line and a caret; the exit
// status is then 1.
#include <CLI/CLI.hpp>

#include "../common/TargetFlags.h"
#include "llvm/MC/MCAsmBackend.h"
#include "llvm/MC/MCAsmInfo.h"
#include "llvm/MC/MCCodeEmitter.h"
#include "llvm/MC/MCContext.h"
#include "llvm/MC/MCInstPrinter.h"
#include "llvm/MC/MCInstrInfo.h"
#include "llvm/MC/MCObjectFileInfo.h"
#include "llvm/MC/MCObjectWriter.h"
#include "llvm/MC/MCParser/MCAsmParser.h"
#include "llvm/MC/MCParser/MCTargetAsmParser.h"
#include "llvm/MC/MCRegisterInfo.h"
#include "llvm/MC/MCStreamer.h"
#include "llvm/MC/MCSubtargetInfo.h"
#include "llvm/MC/MCTargetOptions.h"
#include "llvm/MC/TargetRegistry.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/FormattedStream.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/SourceMgr.h"
#include "llvm/Support/ToolOutputFile.h"
#include "llvm/TargetParser/Triple.h"

using namespace llvm;

// Defined by libTRaX.so; calling them also keeps the library linked under
// --as-needed.
extern "C" void LLVMInitializeTRaXTargetInfo();
extern "C" void LLVMInitializeTRaXTargetMC();
extern "C" void LLVMInitializeTRaXAsmParser();

static int fail(const Twine &Message) {
  errs() << "trax-as: error: " << Message << "\n";
  return 1;
}

int main(int argc, char **argv) {
  CLI::App App{
      "trax-as: assembles TRaX assembly into an ELF32 object (docs/tools.md)"};
  std::string Input = "-", Output, FileType = "obj", Features;
  bool ShowEncoding = false;
  std::vector<std::string> IncludeDirs;
  App.add_option("input", Input, "assembly file ('-' for standard input)")
      ->capture_default_str();
  App.add_option("-o,--output", Output,
                 "output file (default: <input>.o, or stdout for asm)");
  App.add_option("--filetype", FileType,
                 "obj: ELF object; asm: canonical assembly")
      ->check(CLI::IsMember({"obj", "asm"}))
      ->capture_default_str();
  App.add_flag("--show-encoding", ShowEncoding,
               "prints assembly with each instruction's encoding (implies "
               "--filetype=asm)");
  App.add_option("--mattr", Features, "target features, e.g. +fma");
  // One directory per -I: a vector option would otherwise swallow the input
  // file too (and assemble standard input).
  App.add_option("-I", IncludeDirs, "directory searched by .include")
      ->allow_extra_args(false);
  // llvm-mc spellings, so that lit tests read like LLVM's.
  for (int I = 1; I < argc; ++I) {
    static std::string Storage[64];
    std::string_view A = argv[I];
    if (I < 64 && (A == "-show-encoding" || A.starts_with("-filetype=") ||
                   A.starts_with("-mattr=")))
      argv[I] = (Storage[I] = "-" + std::string(A)).data();
  }
  try {
    App.parse(argc, argv);
  } catch (const CLI::ParseError &E) {
    if (E.get_exit_code() == 0) // --help
      return App.exit(E);
    return fail(std::string(E.what()) + " (see trax-as --help)");
  }
  if (ShowEncoding)
    FileType = "asm";
  bool Object = FileType == "obj";
  if (Output.empty())
    Output = Object ? (Input == "-" ? std::string("a.o")
                                    : (sys::path::stem(Input) + ".o").str())
                    : std::string("-");

  LLVMInitializeTRaXTargetInfo();
  LLVMInitializeTRaXTargetMC();
  LLVMInitializeTRaXAsmParser();
  const std::string TripleName = "trax-unknown-elf";
  Triple TheTriple(TripleName);
  std::string Error;
  const Target *TheTarget = TargetRegistry::lookupTarget(TripleName, Error);
  if (!TheTarget)
    return fail("the TRaX target is not available: " + Error);
  if (auto Bad =
          trax::tools::checkTargetFlags(*TheTarget, TripleName, "", Features))
    return fail("--mattr: " + *Bad);

  auto BufferOrErr = MemoryBuffer::getFileOrSTDIN(Input, /*IsText=*/true);
  if (!BufferOrErr)
    return fail(Input + ": " + BufferOrErr.getError().message());
  SourceMgr SrcMgr;
  SrcMgr.AddNewSourceBuffer(std::move(*BufferOrErr), SMLoc());
  SrcMgr.setIncludeDirs(IncludeDirs);

  MCTargetOptions Options;
  Options.ShowMCEncoding = ShowEncoding;
  Options.AsmVerbose =
      true; // comments (the encodings) are printed only in verbose mode
  std::unique_ptr<MCRegisterInfo> MRI(TheTarget->createMCRegInfo(TripleName));
  std::unique_ptr<MCAsmInfo> MAI(
      TheTarget->createMCAsmInfo(*MRI, TripleName, Options));
  MAI->setPreserveAsmComments(
      false); // do not echo the input's comments (nor CHECK lines)
  std::unique_ptr<MCInstrInfo> MCII(TheTarget->createMCInstrInfo());
  std::unique_ptr<MCSubtargetInfo> STI(
      TheTarget->createMCSubtargetInfo(TripleName, "generic", Features));
  if (!MRI || !MAI || !MCII || !STI)
    return fail("the TRaX target description is incomplete");
  MCContext Ctx(TheTriple, MAI.get(), MRI.get(), STI.get(), &SrcMgr, &Options);
  std::unique_ptr<MCObjectFileInfo> MOFI(
      TheTarget->createMCObjectFileInfo(Ctx, /*PIC=*/false));
  Ctx.setObjectFileInfo(MOFI.get());

  std::error_code EC;
  auto Out = std::make_unique<ToolOutputFile>(
      Output, EC, Object ? sys::fs::OF_None : sys::fs::OF_Text);
  if (EC)
    return fail("cannot open " + Output + ": " + EC.message());

  std::unique_ptr<MCStreamer> Streamer;
  if (Object) {
    std::unique_ptr<MCAsmBackend> Backend(
        TheTarget->createMCAsmBackend(*STI, *MRI, Options));
    std::unique_ptr<MCCodeEmitter> Emitter(
        TheTarget->createMCCodeEmitter(*MCII, Ctx));
    if (!Backend || !Emitter)
      return fail("the TRaX target cannot write objects");
    auto Writer = Backend->createObjectWriter(Out->os());
    Streamer.reset(TheTarget->createMCObjectStreamer(
        TheTriple, Ctx, std::move(Backend), std::move(Writer),
        std::move(Emitter), *STI));
  } else {
    // The asm streamer takes ownership of the printer.
    MCInstPrinter *Printer =
        TheTarget->createMCInstPrinter(TheTriple, 0, *MAI, *MCII, *MRI);
    if (!Printer)
      return fail("the TRaX target has no instruction printer");
    std::unique_ptr<MCCodeEmitter> Emitter;
    std::unique_ptr<MCAsmBackend> Backend;
    if (ShowEncoding) {
      Emitter.reset(TheTarget->createMCCodeEmitter(*MCII, Ctx));
      Backend.reset(TheTarget->createMCAsmBackend(*STI, *MRI, Options));
    }
    Streamer.reset(TheTarget->createAsmStreamer(
        Ctx, std::make_unique<formatted_raw_ostream>(Out->os()), Printer,
        std::move(Emitter), std::move(Backend)));
  }

  std::unique_ptr<MCAsmParser> Parser(
      createMCAsmParser(SrcMgr, Ctx, *Streamer, *MAI));
  std::unique_ptr<MCTargetAsmParser> TargetParser(
      TheTarget->createMCAsmParser(*STI, *Parser, *MCII, Options));
  if (!TargetParser)
    return fail("the TRaX target has no assembly parser");
  Parser->setTargetParser(*TargetParser);
  if (Parser->Run(/*NoInitialTextSection=*/false) || Ctx.hadError())
    return 1; // the diagnostics are already printed, located
  Out->keep();
  return 0;
}
