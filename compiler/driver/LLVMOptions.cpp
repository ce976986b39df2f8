#include "LLVMOptions.h"

#include <llvm/ADT/StringRef.h>
#include <llvm/Support/CommandLine.h>
#include <llvm/Support/DynamicLibrary.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/raw_ostream.h>

#include <cstdlib>

namespace trax::driver {

bool applyLLVMOptions(const std::vector<std::string> &args,
                      const Toolchain &toolchain) {
  if (args.empty())
    return true;
  // The same library Backend.cpp loads (TRAX_BACKEND_LIBRARY overrides it);
  // loading it twice is harmless, and without it only LLVM's own options are
  // known.
  std::string library = toolchain.backendLibrary;
  if (const char *override = std::getenv("TRAX_BACKEND_LIBRARY"))
    library = override;
  if (llvm::sys::fs::exists(library))
    llvm::sys::DynamicLibrary::LoadLibraryPermanently(library.c_str());

  const char *program = "trax-cc";
  std::vector<const char *> argv = {program};
  for (const std::string &a : args)
    argv.push_back(a.c_str());
  std::string messages;
  llvm::raw_string_ostream errors(messages);
  // With an error stream llvm::cl reports instead of exiting.
  if (llvm::cl::ParseCommandLineOptions(int(argv.size()), argv.data(), "",
                                        &errors))
    return true;
  // llvm::cl's lines start with the program name and suggest `--help`, which
  // lists trax-cc's options, not LLVM's: say it trax-cc's way.
  llvm::SmallVector<llvm::StringRef, 4> lines;
  llvm::StringRef(messages).split(lines, '\n', -1, false);
  for (llvm::StringRef line : lines) {
    line.consume_front(std::string(program) + ": ");
    line = line.split("  Try: ").first.rtrim();
    llvm::errs() << "trax-cc: error: -mllvm: " << line << "\n";
  }
  return false;
}

} // namespace trax::driver
