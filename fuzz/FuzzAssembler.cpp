// The TRaX assembler (the backend's MC AsmParser, as trax-as runs it) assembling into an
// in-memory ELF object. Errors must be diagnostics, never a crash, an assertion or
// report_fatal_error. Inputs with .include/.incbin are skipped: those read host files.
#include "llvm/MC/MCAsmBackend.h"
#include "llvm/MC/MCAsmInfo.h"
#include "llvm/MC/MCCodeEmitter.h"
#include "llvm/MC/MCContext.h"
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
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/SourceMgr.h"
#include "llvm/Support/raw_ostream.h"
#include "llvm/TargetParser/Triple.h"

#include <cstdlib>
#include <string_view>

using namespace llvm;

extern "C" void LLVMInitializeTRaXTargetInfo();
extern "C" void LLVMInitializeTRaXTargetMC();
extern "C" void LLVMInitializeTRaXAsmParser();

namespace {

const char *const TripleName = "trax-unknown-elf";

struct TargetParts {
  const Target *TheTarget = nullptr;
  std::unique_ptr<MCRegisterInfo> MRI;
  std::unique_ptr<MCAsmInfo> MAI;
  std::unique_ptr<MCInstrInfo> MCII;
  std::unique_ptr<MCSubtargetInfo> STI;
  MCTargetOptions Options;
};

TargetParts &target() {
  static TargetParts T = [] {
    LLVMInitializeTRaXTargetInfo();
    LLVMInitializeTRaXTargetMC();
    LLVMInitializeTRaXAsmParser();
    TargetParts P;
    std::string Error;
    P.TheTarget = TargetRegistry::lookupTarget(TripleName, Error);
    if (!P.TheTarget) {
      errs() << "fuzz-asm: " << Error << "\n";
      std::abort();
    }
    P.MRI.reset(P.TheTarget->createMCRegInfo(TripleName));
    P.MAI.reset(P.TheTarget->createMCAsmInfo(*P.MRI, TripleName, P.Options));
    P.MCII.reset(P.TheTarget->createMCInstrInfo());
    P.STI.reset(P.TheTarget->createMCSubtargetInfo(TripleName, "generic", "+fma"));
    return P;
  }();
  return T;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  std::string_view text(reinterpret_cast<const char *>(data), size);
  if (text.find(".inc") != std::string_view::npos)
    return 0;
  TargetParts &T = target();
  SourceMgr SrcMgr;
  SrcMgr.AddNewSourceBuffer(MemoryBuffer::getMemBufferCopy(StringRef(text.data(), size), "fuzz.s"),
                            SMLoc());
  SrcMgr.setDiagHandler([](const SMDiagnostic &, void *) {}); // errors are expected
  Triple TheTriple(TripleName);
  MCContext Ctx(TheTriple, T.MAI.get(), T.MRI.get(), T.STI.get(), &SrcMgr, &T.Options);
  std::unique_ptr<MCObjectFileInfo> MOFI(T.TheTarget->createMCObjectFileInfo(Ctx, false));
  Ctx.setObjectFileInfo(MOFI.get());
  Ctx.setDiagnosticHandler([](const SMDiagnostic &, bool, const SourceMgr &,
                              std::vector<const MDNode *> &) {});

  SmallString<4096> Object;
  raw_svector_ostream OS(Object);
  std::unique_ptr<MCAsmBackend> Backend(T.TheTarget->createMCAsmBackend(*T.STI, *T.MRI, T.Options));
  std::unique_ptr<MCCodeEmitter> Emitter(T.TheTarget->createMCCodeEmitter(*T.MCII, Ctx));
  auto Writer = Backend->createObjectWriter(OS);
  std::unique_ptr<MCStreamer> Streamer(T.TheTarget->createMCObjectStreamer(
      TheTriple, Ctx, std::move(Backend), std::move(Writer), std::move(Emitter), *T.STI));
  std::unique_ptr<MCAsmParser> Parser(createMCAsmParser(SrcMgr, Ctx, *Streamer, *T.MAI));
  std::unique_ptr<MCTargetAsmParser> TargetParser(
      T.TheTarget->createMCAsmParser(*T.STI, *Parser, *T.MCII, T.Options));
  Parser->setTargetParser(*TargetParser);
  (void)Parser->Run(/*NoInitialTextSection=*/false);
  return 0;
}
