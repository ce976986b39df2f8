#include "HostBuild.h"

#include "FrontEnd.h"

#include <llvm/IR/Constants.h>
#include <llvm/IR/Module.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/FileUtilities.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Program.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/raw_ostream.h>

#include <optional>

namespace trax::driver {

namespace {

// The .trax.slots mask the TRaX build of the same sources gets (this trax-cc
// with -emit-llvm, which needs no backend), so that the host runtime builds
// the same scene parts at the same addresses as trax-sim.
std::optional<uint64_t> traxSlotMask(const Options &options,
                                     const Toolchain &toolchain,
                                     llvm::LLVMContext &context) {
  llvm::SmallString<128> bitcode;
  if (llvm::sys::fs::createTemporaryFile("trax-cc-slots", "bc", bitcode))
    return std::nullopt;
  llvm::FileRemover removeBitcode(bitcode);
  std::string self = toolchain.binDir + "/trax-cc";
  std::vector<std::string> args = {
      self, "-O" + std::to_string(options.optLevel), "-std=" + options.standard,
      "-w", "-emit-llvm"};
  for (const std::string &a : options.frontEndArgs)
    args.push_back(a);
  for (const std::string &input : options.inputs)
    args.push_back(input);
  args.push_back("-o");
  args.push_back(std::string(bitcode));
  std::vector<llvm::StringRef> refs(args.begin(), args.end());
  if (llvm::sys::ExecuteAndWait(self, refs) != 0)
    return std::nullopt;
  llvm::SMDiagnostic error;
  std::unique_ptr<llvm::Module> module =
      llvm::parseIRFile(bitcode, error, context);
  if (!module)
    return std::nullopt;
  for (const llvm::GlobalVariable &g : module->globals())
    if (g.getSection() == ".trax.slots" && g.hasInitializer())
      if (auto *mask = llvm::dyn_cast<llvm::ConstantInt>(g.getInitializer()))
        return mask->getZExtValue();
  return std::nullopt;
}

} // namespace

int buildForHost(const Options &options, const Toolchain &toolchain) {
  // Same diagnostics as a TRaX build: a program that passes --host also builds
  // for TRaX.
  llvm::LLVMContext context;
  for (const std::string &input : options.inputs) {
    SourceFacts facts;
    Options checked = options;
    checked.stage = Stage::Link;
    compileSource(checked, toolchain, input, context, facts,
                  /*syntaxOnly=*/true);
    if (facts.hadErrors)
      return 1;
  }
  if (options.stage == Stage::SyntaxOnly)
    return 0;

  std::string clangxx = toolchain.clangExecutable + "++";
  std::vector<std::string> args = {
      clangxx, "-std=" + options.standard,
      "-O" + std::to_string(options.optLevel),
      // The same arithmetic as TRaX: no contraction, unsigned char, no errno.
      "-ffp-contract=off", "-funsigned-char", "-fno-math-errno", "-DTRAX=0",
      "-DTRAX_HOST=1", "-isystem", toolchain.runtimeInclude};
  if (options.debugInfo)
    args.push_back("-g");
  // Only the host build gets double (the TRaX check above stays float).
  if (options.reference)
    args.push_back("-DTRAX_REAL_DOUBLE=1");
  // Flags the host runtime was built with that its programs need too
  // (sanitizers).
  if (auto flags = llvm::MemoryBuffer::getFile(toolchain.hostLibraryDir +
                                               "/trax/host-flags.txt")) {
    llvm::SmallVector<llvm::StringRef, 4> words;
    (*flags)->getBuffer().split(words, ' ', -1, false);
    for (llvm::StringRef w : words)
      if (!w.trim().empty())
        args.push_back(w.trim().str());
  }
  for (const std::string &a : options.frontEndArgs)
    args.push_back(a);
  if (options.stage == Stage::Compile)
    args.push_back("-c");
  else if (options.stage == Stage::Assembly)
    args.push_back("-S");
  for (const std::string &input : options.inputs)
    args.push_back(input);
  // The program's slot mask, for the host runtime's scene loader
  // (trax_host_slots_read, runtime/host/HostMain.cpp).
  llvm::SmallString<128> maskSource;
  std::optional<llvm::FileRemover> removeMaskSource;
  if (options.stage == Stage::Link) {
    std::optional<uint64_t> mask = traxSlotMask(options, toolchain, context);
    if (!mask) {
      llvm::errs() << "trax-cc: warning: no .trax.slots mask for the host "
                      "build; it builds every scene part the files allow\n";
    } else if (!llvm::sys::fs::createTemporaryFile("trax-cc-slots", "cpp",
                                                   maskSource)) {
      removeMaskSource.emplace(maskSource);
      std::error_code ec;
      llvm::raw_fd_ostream out(maskSource, ec);
      out << "extern \"C\" const unsigned long long trax_host_slots_read = "
          << *mask << "ull;\n";
      out.close();
      if (!ec && !out.has_error())
        args.push_back(std::string(maskSource));
    }
  }
  if (!options.output.empty()) {
    args.push_back("-o");
    args.push_back(options.output);
  }
  if (options.stage == Stage::Link) {
    args.push_back("-L" + toolchain.hostLibraryDir);
    args.push_back("-Wl,-rpath," + toolchain.hostLibraryDir);
    args.push_back("-ltrax_host");
    for (const std::string &a : options.linkArgs)
      args.push_back(a);
    args.push_back("-lpthread");
  }
  std::vector<llvm::StringRef> refs(args.begin(), args.end());
  if (options.verbose) {
    llvm::errs() << "trax-cc: host build:";
    for (const std::string &a : args)
      llvm::errs() << ' ' << a;
    llvm::errs() << '\n';
  }
  std::string error;
  int rc =
      llvm::sys::ExecuteAndWait(clangxx, refs, std::nullopt, {}, 0, 0, &error);
  if (rc < 0) {
    llvm::errs() << "trax-cc: error: cannot run '" << clangxx << "': " << error
                 << "\n";
    return 1;
  }
  return rc == 0 ? 0 : 1;
}

} // namespace trax::driver
