// trax-cc: compile C++ for TRaX. Front end in process, IR retargeted to TRaX,
// the whole program (sources + runtime bitcode) linked, internalised, inlined
// and optimised with the TRaX TargetMachine, then code generation and trax-ld.
// See docs/driver.md.
#include "Backend.h"
#include "FrontEnd.h"
#include "HostBuild.h"
#include "Optimize.h"
#include "Options.h"
#include "Retarget.h"
#include "SlotMask.h"
#include "Toolchain.h"
#include "WholeProgram.h"

#include <llvm/Bitcode/BitcodeWriter.h>
#include <llvm/IR/Verifier.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Support/CrashRecoveryContext.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/FileUtilities.h>
#include <llvm/Support/InitLLVM.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/Program.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/Transforms/Utils/Cloning.h>

#include <cstdlib>

using namespace trax::driver;

namespace {

bool isSource(llvm::StringRef path) {
  llvm::StringRef ext = llvm::sys::path::extension(path);
  return ext == ".cpp" || ext == ".cc" || ext == ".cxx" || ext == ".C" ||
         ext == ".c" || ext == ".c++" || path == "-";
}

bool isBitcodeFile(const std::string &path) {
  auto buffer = llvm::MemoryBuffer::getFile(path);
  if (!buffer)
    return false;
  llvm::StringRef data = (*buffer)->getBuffer();
  return data.starts_with("BC\xC0\xDE");
}

std::string replaceExtension(const std::string &input, const char *ext) {
  llvm::SmallString<128> name(llvm::sys::path::filename(input));
  llvm::sys::path::replace_extension(name, ext);
  return std::string(name);
}

bool writeIR(const llvm::Module &module, const std::string &path, bool text) {
  std::error_code ec;
  llvm::raw_fd_ostream out(
      path, ec, text ? llvm::sys::fs::OF_Text : llvm::sys::fs::OF_None);
  if (ec) {
    llvm::errs() << "trax-cc: error: cannot write '" << path
                 << "': " << ec.message() << "\n";
    return false;
  }
  if (text)
    module.print(out, nullptr);
  else
    llvm::WriteBitcodeToFile(module, out);
  return true;
}

bool verify(const llvm::Module &module, const std::string &what) {
  std::string message;
  llvm::raw_string_ostream os(message);
  if (llvm::verifyModule(module, &os)) {
    llvm::errs() << "trax-cc: internal error: invalid IR for '" << what
                 << "':\n"
                 << message;
    return false;
  }
  return true;
}

int runLinker(const Options &options, const Toolchain &toolchain,
              const std::vector<std::string> &objects,
              const std::string &output) {
  std::string linker = toolchain.binDir + "/trax-ld";
  if (!llvm::sys::fs::exists(linker)) {
    llvm::errs() << "trax-cc: error: the linker '" << linker
                 << "' does not exist\n";
    return 1;
  }
  std::vector<std::string> args = {linker, "-o", output};
  args.insert(args.end(), objects.begin(), objects.end());
  for (const std::string &a : options.linkArgs)
    args.push_back(a);
  if (options.verbose) {
    llvm::errs() << "trax-cc: link:";
    for (const std::string &a : args)
      llvm::errs() << ' ' << a;
    llvm::errs() << '\n';
  }
  std::vector<llvm::StringRef> refs(args.begin(), args.end());
  std::string error;
  int rc =
      llvm::sys::ExecuteAndWait(linker, refs, std::nullopt, {}, 0, 0, &error);
  if (rc < 0)
    llvm::errs() << "trax-cc: error: cannot run '" << linker << "': " << error
                 << "\n";
  return rc == 0 ? 0 : 1;
}

class Compilation {
public:
  Compilation(const Options &options, const Toolchain &toolchain)
      : options_(options), toolchain_(toolchain) {}

  int run() {
    bool traxMainReported = false;
    std::vector<std::unique_ptr<llvm::Module>> modules;
    std::vector<std::string> names;
    std::vector<std::string> objects; // ELF objects for trax-ld (from trax-as)
    int status = 0;
    for (const std::string &input : options_.inputs) {
      std::unique_ptr<llvm::Module> module;
      if (input != "-" && !llvm::sys::fs::exists(input)) {
        llvm::errs() << "trax-cc: error: no such file or directory: '" << input
                     << "'\n";
        status = 1;
        continue;
      }
      if (isSource(input)) {
        SourceFacts facts;
        bool syntaxOnly = options_.stage == Stage::SyntaxOnly;
        module = compileSource(options_, toolchain_, input, context_, facts,
                               syntaxOnly);
        if (facts.hadErrors) {
          status = 1;
          if (options_.stage == Stage::Link && options_.inputs.size() == 1 &&
              !facts.definesTraxMain)
            traxMainReported = true;
          continue;
        }
        if (syntaxOnly)
          continue;
      } else if (!llvm::sys::fs::exists(input)) {
        llvm::errs() << "trax-cc: error: no such file or directory: '" << input
                     << "'\n";
        status = 1;
        continue;
      } else if (isBitcodeFile(input) ||
                 llvm::sys::path::extension(input) == ".ll") {
        llvm::SMDiagnostic diagnostic;
        // LLVM's bitcode reader can crash on corrupt bitcode: recover, name
        // the file and stop without touching the half-read module's state.
        llvm::CrashRecoveryContext::Enable();
        llvm::CrashRecoveryContext recovery;
        if (!recovery.RunSafely([&] {
              module = llvm::parseIRFile(input, diagnostic, context_);
            })) {
          llvm::errs() << "trax-cc: error: " << input
                       << ": malformed bitcode (the LLVM bitcode reader "
                          "crashed)\n";
          std::_Exit(1);
        }
        llvm::CrashRecoveryContext::Disable();
        if (!module) {
          diagnostic.print("trax-cc", llvm::errs());
          status = 1;
          continue;
        }
      } else {
        objects.push_back(input); // an ELF object: trax-ld checks it
        continue;
      }
      retargetToTrax(*module);
      if (!verify(*module, input))
        return 1;
      if (options_.stage == Stage::Link) {
        modules.push_back(std::move(module));
        names.push_back(input);
      } else if (int rc = compileAlone(*module, input)) {
        status = rc;
      }
    }
    if (status || options_.stage != Stage::Link)
      return status;
    if (modules.empty()) {
      if (objects.empty()) {
        llvm::errs() << "trax-cc: error: nothing to link\n";
        return 1;
      }
      return runLinker(options_, toolchain_, objects, outputName("a.out"));
    }
    return linkWholeProgram(std::move(modules), names, objects,
                            traxMainReported);
  }

private:
  std::string outputName(const std::string &fallback) const {
    return options_.output.empty() ? fallback : options_.output;
  }

  llvm::TargetMachine *targetMachine(bool required) {
    if (!machine_ && !machineError_.size()) {
      machine_ = createTraxTargetMachine(options_, toolchain_, machineError_);
    }
    if (!machine_ && required)
      llvm::errs() << "trax-cc: error: " << machineError_
                   << "; only -emit-llvm output is possible\n";
    return machine_.get();
  }

  // -c, -S and -S -emit-llvm: one translation unit on its own.
  int compileAlone(llvm::Module &module, const std::string &input) {
    if (options_.stage == Stage::Compile) {
      // Objects stay bitcode: the whole program is optimised again when it is
      // linked.
      // No TargetMachine: the bitcode must not depend on whether (or which)
      // backend library is loadable; target-specific optimisation happens at
      // link time.
      optimizeModule(module, nullptr, options_.optLevel, Pipeline::PreLink);
      std::string out =
          outputName(replaceExtension(input, options_.emitLLVM ? "bc" : "o"));
      return writeIR(module, out, false) ? 0 : 1;
    }
    llvm::TargetMachine *machine = targetMachine(!options_.emitLLVM);
    if (!machine && !options_.emitLLVM)
      return 1;
    optimizeModule(module, machine, options_.optLevel, Pipeline::PerModule);
    if (options_.emitLLVM)
      return writeIR(module, outputName(replaceExtension(input, "ll")), true)
                 ? 0
                 : 1;
    std::string error;
    if (!emitMachineCode(module, *machine, true,
                         outputName(replaceExtension(input, "s")), error)) {
      llvm::errs() << "trax-cc: error: " << error << "\n";
      return 1;
    }
    return 0;
  }

  int linkWholeProgram(std::vector<std::unique_ptr<llvm::Module>> modules,
                       const std::vector<std::string> &names,
                       const std::vector<std::string> &objects,
                       bool traxMainReported) {
    if (!llvm::sys::fs::exists(toolchain_.runtimeBitcode)) {
      llvm::errs() << "trax-cc: error: the runtime bitcode '"
                   << toolchain_.runtimeBitcode
                   << "' does not exist (build target trax_runtime)\n";
      return 1;
    }
    std::unique_ptr<llvm::Module> program = linkProgram(
        std::move(modules), toolchain_.runtimeBitcode, names, traxMainReported);
    if (!program)
      return 1;
    retargetToTrax(*program);
    prepareForWholeProgramOptimisation(*program, options_.optLevel > 0);
    llvm::TargetMachine *machine = targetMachine(!options_.emitLLVM);
    if (!machine && !options_.emitLLVM)
      return 1;
    optimizeModule(*program, machine, options_.optLevel, Pipeline::PerModule);
    recordSlotMask(*program, slotMaskOf(*program, machine));
    if (!verify(*program, "the linked program"))
      return 1;
    std::string output = outputName("a.out");
    if (options_.emitLLVM)
      return writeIR(*program, output,
                     output == "-" ||
                         llvm::sys::path::extension(output) == ".ll")
                 ? 0
                 : 1;

    llvm::SmallString<128> object;
    if (auto ec = llvm::sys::fs::createTemporaryFile("trax-cc", "o", object)) {
      llvm::errs() << "trax-cc: error: cannot create a temporary file: "
                   << ec.message() << "\n";
      return 1;
    }
    llvm::FileRemover removeObject(object);
    std::string error;
    if (!emitMachineCode(*program, *machine, false, std::string(object),
                         error)) {
      llvm::errs() << "trax-cc: error: " << error << "\n";
      return 1;
    }
    std::vector<std::string> inputs = {std::string(object)};
    inputs.insert(inputs.end(), objects.begin(), objects.end());
    return runLinker(options_, toolchain_, inputs, output);
  }

  // At -O0 the header addresses are not folded to constants (they pass through
  // allocas), which would make the mask all ones; the mask of an optimised copy
  // is just as valid (the optimiser removes header reads but never adds any,
  // and a read it removed is unused).
  uint64_t slotMaskOf(const llvm::Module &program,
                      llvm::TargetMachine *machine) {
    if (options_.optLevel > 0)
      return computeSlotMask(program);
    std::unique_ptr<llvm::Module> copy = llvm::CloneModule(program);
    for (llvm::Function &f : *copy) {
      f.removeFnAttr(llvm::Attribute::OptimizeNone);
      f.removeFnAttr(llvm::Attribute::NoInline);
    }
    prepareForWholeProgramOptimisation(*copy, /*inlineEverything=*/true);
    optimizeModule(*copy, machine, 1, Pipeline::PerModule);
    return computeSlotMask(*copy);
  }

  const Options &options_;
  const Toolchain &toolchain_;
  llvm::LLVMContext context_;
  std::unique_ptr<llvm::TargetMachine> machine_;
  std::string machineError_;
};

} // namespace

int main(int argc, char **argv) {
  llvm::InitLLVM init(argc, argv);
  int exitCode = 0;
  std::optional<Options> options = parseOptions(argc, argv, exitCode);
  if (!options)
    return exitCode;
  Toolchain toolchain = findToolchain(argv[0]);
  if (options->host)
    return buildForHost(*options, toolchain);
  Compilation compilation(*options, toolchain);
  return compilation.run();
}
