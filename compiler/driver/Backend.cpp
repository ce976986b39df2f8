#include "Backend.h"

#include "AsmLocations.h"
#include "Retarget.h"

#include <llvm/Demangle/Demangle.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/DiagnosticInfo.h>
#include <llvm/IR/DiagnosticPrinter.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/LegacyPassManager.h>
#include <llvm/MC/TargetRegistry.h>
#include <llvm/Support/DynamicLibrary.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/WithColor.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/Target/TargetOptions.h>

#include <cstdlib>

namespace trax::driver {

namespace {
// Calls the backend's LLVMInitialize* entry points if its static constructors
// did not register the target already.
void initialiseTarget() {
  for (const char *entry :
       {"LLVMInitializeTRaXTargetInfo", "LLVMInitializeTRaXTarget",
        "LLVMInitializeTRaXTargetMC", "LLVMInitializeTRaXAsmPrinter"}) {
    if (void *f = llvm::sys::DynamicLibrary::SearchForAddressOfSymbol(entry))
      reinterpret_cast<void (*)()>(f)();
  }
}

// The backend's errors in the user's terms, `file:line:col: error: message` as
// clang prints them: inline asm (through the locations AsmLocations recorded
// when the front end still knew them), calls to functions declared with an
// error attribute, and whatever carries a debug location. Errors are counted,
// so that code generation finishes, the output is dropped and trax-cc exits 1,
// instead of LLVM's default report and exit in the middle of a pass.
class BackendDiagnostics : public llvm::DiagnosticHandler {
public:
  explicit BackendDiagnostics(const llvm::Module &module)
      : locations_(asmLocations(module)) {}

  unsigned errors() const { return errors_; }

  bool handleDiagnostics(const llvm::DiagnosticInfo &info) override {
    llvm::DiagnosticSeverity severity = info.getSeverity();
    if (const auto *d = llvm::dyn_cast<llvm::DiagnosticInfoInlineAsm>(&info)) {
      report(severity, locationOf(d->getLocCookie(), d->getInstruction()),
             d->getMsgStr().str());
    } else if (const auto *d =
                   llvm::dyn_cast<llvm::DiagnosticInfoSrcMgr>(&info)) {
      if (!d->isInlineAsmDiag())
        return false;
      const llvm::SMDiagnostic &asmError = d->getSMDiag();
      report(severity, locationOf(d->getLocCookie(), nullptr),
             asmError.getMessage().str());
      showAsmLine(asmError);
    } else if (const auto *d =
                   llvm::dyn_cast<llvm::DiagnosticInfoDontCall>(&info)) {
      std::string message = "call to '" + llvm::demangle(d->getFunctionName()) +
                            "' declared with '" +
                            (severity == llvm::DS_Error ? "error" : "warning") +
                            "' attribute";
      if (!d->getNote().empty())
        message += ": " + d->getNote().str();
      report(severity, locationOf(d->getLocCookie(), nullptr), message);
    } else if (severity == llvm::DS_Error) {
      reportOther(info);
    } else {
      return false; // warnings and remarks: LLVM's default
    }
    if (severity == llvm::DS_Error)
      ++errors_;
    return true;
  }

private:
  std::optional<AsmLocation> locationOf(uint64_t cookie,
                                        const llvm::Instruction *origin) const {
    if (auto found = locations_.find(cookie);
        cookie && found != locations_.end())
      return found->second;
    if (origin && origin->getDebugLoc())
      return AsmLocation{origin->getDebugLoc()->getFilename().str(),
                         origin->getDebugLoc().getLine(),
                         origin->getDebugLoc().getCol()};
    return std::nullopt;
  }

  static void report(llvm::DiagnosticSeverity severity,
                     const std::optional<AsmLocation> &location,
                     const std::string &message) {
    llvm::raw_ostream &os = llvm::errs();
    if (location)
      os << location->file << ':' << location->line << ':' << location->column
         << ": ";
    else
      os << "trax-cc: ";
    switch (severity) {
    case llvm::DS_Error:
      llvm::WithColor::error(os);
      break;
    case llvm::DS_Warning:
      llvm::WithColor::warning(os);
      break;
    case llvm::DS_Remark:
      llvm::WithColor::remark(os);
      break;
    case llvm::DS_Note:
      llvm::WithColor::note(os);
      break;
    }
    os << message << '\n';
  }

  // The assembler's view, as clang shows it: the line of the expanded asm.
  static void showAsmLine(const llvm::SMDiagnostic &asmError) {
    if (!asmError.getSourceMgr())
      return;
    llvm::SMDiagnostic note(*asmError.getSourceMgr(), asmError.getLoc(),
                            "<inline asm>", asmError.getLineNo(),
                            asmError.getColumnNo(), llvm::SourceMgr::DK_Note,
                            "instantiated into assembly here",
                            asmError.getLineContents(), asmError.getRanges());
    note.print(nullptr, llvm::errs());
  }

  // Backend errors of other kinds (an unsupported operation): at their debug
  // location when they have one (-g), else naming the function.
  static void reportOther(const llvm::DiagnosticInfo &info) {
    std::string message;
    std::optional<AsmLocation> location;
    if (const auto *d =
            llvm::dyn_cast<llvm::DiagnosticInfoUnsupported>(&info)) {
      message = "in function '" + llvm::demangle(d->getFunction().getName()) +
                "': " + d->getMessage().str();
      if (d->isLocationAvailable()) {
        llvm::StringRef file;
        unsigned line, column;
        d->getLocation(file, line, column);
        location = AsmLocation{file.str(), line, column};
      }
    } else {
      llvm::raw_string_ostream os(message);
      llvm::DiagnosticPrinterRawOStream printer(os);
      info.print(printer);
    }
    report(llvm::DS_Error, location, message);
  }

  std::unordered_map<uint64_t, AsmLocation> locations_;
  unsigned errors_ = 0;
};
} // namespace

std::unique_ptr<llvm::TargetMachine>
createTraxTargetMachine(const Options &options, const Toolchain &toolchain,
                        std::string &error) {
  std::string library = toolchain.backendLibrary;
  if (const char *override = std::getenv("TRAX_BACKEND_LIBRARY"))
    library = override;
  std::string lookupError;
  const llvm::Target *target =
      llvm::TargetRegistry::lookupTarget(traxTriple, lookupError);
  if (!target) {
    if (!llvm::sys::fs::exists(library)) {
      error = "the TRaX backend library '" + library +
              "' does not exist (build target TRaX)";
      return nullptr;
    }
    std::string loadError;
    if (llvm::sys::DynamicLibrary::LoadLibraryPermanently(library.c_str(),
                                                          &loadError)) {
      error = "cannot load the TRaX backend '" + library + "': " + loadError;
      return nullptr;
    }
    target = llvm::TargetRegistry::lookupTarget(traxTriple, lookupError);
    if (!target) {
      initialiseTarget();
      target = llvm::TargetRegistry::lookupTarget(traxTriple, lookupError);
    }
    if (!target) {
      error = "the library '" + library +
              "' does not register the TRaX target: " + lookupError;
      return nullptr;
    }
  }
  std::string features;
  if (options.fma)
    features += "+fma";
  if (options.approxSpecial)
    features += std::string(features.empty() ? "" : ",") + "+approx";
  llvm::TargetOptions targetOptions;
  auto level = options.optLevel == 0   ? llvm::CodeGenOptLevel::None
               : options.optLevel == 1 ? llvm::CodeGenOptLevel::Less
               : options.optLevel == 2 ? llvm::CodeGenOptLevel::Default
                                       : llvm::CodeGenOptLevel::Aggressive;
  std::unique_ptr<llvm::TargetMachine> machine(
      target->createTargetMachine(traxTriple, "", features, targetOptions,
                                  llvm::Reloc::Static, std::nullopt, level));
  if (!machine)
    error = "the TRaX backend could not create a target machine";
  return machine;
}

bool emitMachineCode(llvm::Module &module, llvm::TargetMachine &machine,
                     bool assembly, const std::string &path,
                     std::string &error) {
  std::error_code ec;
  llvm::raw_fd_ostream out(
      path, ec, assembly ? llvm::sys::fs::OF_Text : llvm::sys::fs::OF_None);
  if (ec) {
    error = "cannot write '" + path + "': " + ec.message();
    return false;
  }
  module.setDataLayout(machine.createDataLayout());
  llvm::legacy::PassManager passes;
  if (machine.addPassesToEmitFile(passes, out, nullptr,
                                  assembly
                                      ? llvm::CodeGenFileType::AssemblyFile
                                      : llvm::CodeGenFileType::ObjectFile)) {
    error = "the TRaX backend cannot emit this file type";
    return false;
  }
  llvm::LLVMContext &context = module.getContext();
  std::unique_ptr<llvm::DiagnosticHandler> previous =
      context.getDiagnosticHandler();
  auto handler = std::make_unique<BackendDiagnostics>(module);
  const BackendDiagnostics &diagnostics = *handler;
  context.setDiagnosticHandler(std::move(handler));
  passes.run(module);
  unsigned errors = diagnostics.errors();
  context.setDiagnosticHandler(std::move(previous));
  out.flush();
  if (errors) {
    if (path != "-")
      llvm::sys::fs::remove(path);
    error = "code generation failed (" + std::to_string(errors) +
            (errors == 1 ? " error)" : " errors)");
    return false;
  }
  return true;
}

} // namespace trax::driver
