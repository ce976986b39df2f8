#include "Backend.h"

#include "Retarget.h"

#include <llvm/IR/LegacyPassManager.h>
#include <llvm/MC/TargetRegistry.h>
#include <llvm/Support/DynamicLibrary.h>
#include <llvm/Support/FileSystem.h>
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
  passes.run(module);
  out.flush();
  return true;
}

} // namespace trax::driver
