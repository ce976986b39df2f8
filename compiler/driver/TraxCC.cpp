// trax-cc: compile C++ for TRaX. Front end in process, IR retargeted to TRaX,
// the whole program (sources + runtime bitcode) linked, internalised, inlined
// and optimised with the TRaX TargetMachine, then code generation and trax-ld.
// See docs/driver.md.
#include "Backend.h"
#include "DependencyFile.h"
#include "FrontEnd.h"
#include "HostBuild.h"
#include "InvocationCapture.h"
#include "LLVMOptions.h"
#include "Optimize.h"
#include "Options.h"
#include "Preprocess.h"
#include "ReferenceOrigins.h"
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

#include <algorithm>
#include <cstdlib>
#include <optional>

using namespace trax::driver;

namespace {

bool isSource(llvm::StringRef path) {
  llvm::StringRef ext = llvm::sys::path::extension(path);
  return ext == ".cpp" || ext == ".cc" || ext == ".cxx" || ext == ".C" ||
         ext == ".c" || ext == ".c++" || path == "-";
}

// A source by its extension, or by the -x language in force before it.
bool isSourceInput(const Options &options, size_t index) {
  return !options.inputLanguages[index].empty() ||
         isSource(options.inputs[index]);
}

std::vector<size_t> sourceInputs(const Options &options) {
  std::vector<size_t> sources;
  for (size_t i = 0; i < options.inputs.size(); ++i)
    if (isSourceInput(options, i))
      sources.push_back(i);
  return sources;
}

// The options the front end gets for input `index`: its -x language (and a
// standard that fits it: clang refuses -std=c++20 for C and C17 for C++) and
// its dependency file.
Options sourceOptions(const Options &options, size_t index,
                      DependencyFiles &dependencies) {
  Options o = options;
  std::string language = options.inputLanguages[index];
  // clang -E reads standard input as C when no -x says otherwise.
  if (language.empty() && options.inputs[index] == "-" &&
      options.stage == Stage::Preprocess)
    language = "c";
  if (!language.empty()) {
    bool cxxStandard = llvm::StringRef(options.standard).contains("++");
    o.frontEndArgs.insert(o.frontEndArgs.begin(), {"-x", language});
    // After FrontEnd.cpp's own -std=, which follows the file's extension.
    o.frontEndArgs.push_back(language == "c" && cxxStandard
                                 ? std::string("-std=c17")
                                 : "-std=" + options.standard);
  }
  for (std::string &a : dependencies.frontEndArgs(index))
    o.frontEndArgs.push_back(std::move(a));
  return o;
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

// The runtime as TRaX ELF objects (runtime/CMakeLists.txt), beside the runtime
// bitcode: the start-up code and library functions of programs linked from
// objects (`trax-cc -S x.cpp; trax-as x.s -o x.o; trax-cc x.o`).
std::string runtimeArchive(const Toolchain &toolchain) {
  return std::string(llvm::sys::path::parent_path(toolchain.runtimeBitcode)) +
         "/libtrax_rt.a";
}

// `extraArgs` go before the inputs (trax-ld's --input-label and
// --reference-origin for trax-cc's own object); `needsRuntime` adds
// libtrax_rt.a after them.
int runLinker(const Options &options, const Toolchain &toolchain,
              const std::vector<std::string> &objects,
              const std::string &output,
              const std::vector<std::string> &extraArgs = {},
              bool needsRuntime = true) {
  std::string linker = toolchain.binDir + "/trax-ld";
  if (!llvm::sys::fs::exists(linker)) {
    llvm::errs() << "trax-cc: error: the linker '" << linker
                 << "' does not exist\n";
    return 1;
  }
  std::vector<std::string> args = {linker, "-o", output};
  args.insert(args.end(), extraArgs.begin(), extraArgs.end());
  args.insert(args.end(), objects.begin(), objects.end());
  // A whole program has its start-up code and runtime already; ELF objects
  // (from trax-as) need them. The archive's definitions are weak, so an object
  // with its own (the assembly of a whole program) does not clash.
  if (needsRuntime) {
    std::string archive = runtimeArchive(toolchain);
    if (!llvm::sys::fs::exists(archive)) {
      llvm::errs() << "trax-cc: error: the runtime archive '" << archive
                   << "' does not exist (build target trax_runtime_archive)\n";
      return 1;
    }
    args.push_back(archive);
  }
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
      : options_(options), toolchain_(toolchain),
        dependencies_(options, sourceInputs(options)) {}

  int run() {
    bool traxMainReported = false;
    std::vector<std::unique_ptr<llvm::Module>> modules;
    std::vector<std::string> names;
    std::vector<std::string> objects; // ELF objects for trax-ld (from trax-as)
    int status = 0;
    for (size_t index = 0; index < options_.inputs.size(); ++index) {
      const std::string &input = options_.inputs[index];
      std::unique_ptr<llvm::Module> module;
      if (input != "-" && !llvm::sys::fs::exists(input)) {
        llvm::errs() << "trax-cc: error: no such file or directory: '" << input
                     << "'\n";
        status = 1;
        continue;
      }
      if (isSourceInput(options_, index)) {
        if (options_.stage == Stage::Preprocess) {
          status |= preprocessSource(index);
          continue;
        }
        SourceFacts facts;
        bool syntaxOnly = options_.stage == Stage::SyntaxOnly;
        Options sourceOpts = sourceOptions(options_, index, dependencies_);
        bool keepTemps = options_.saveTemps != SaveTemps::None;
        if (keepTemps)
          appendAll(sourceOpts.frontEndArgs, invocationCaptureArgs(false));
        module = compileSource(sourceOpts, toolchain_, input, context_, facts,
                               syntaxOnly);
        if (keepTemps) {
          std::unique_ptr<CapturedInvocation> captured =
              takeCapturedInvocation();
          if (captured &&
              !preprocess(*captured, options_, tempName(input, "ii"), false))
            status = 1;
        }
        if (facts.hadErrors) {
          status = 1;
          if (options_.stage == Stage::Link && options_.inputs.size() == 1 &&
              !facts.definesTraxMain)
            traxMainReported = true;
          continue;
        }
        if (syntaxOnly)
          continue;
      } else if (options_.stage == Stage::Preprocess) {
        llvm::errs() << "trax-cc: warning: " << input
                     << ": not a source, unused with -E\n";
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
      retargetToTrax(*module, options_.fma);
      if (!verify(*module, input))
        return 1;
      if (options_.saveTemps != SaveTemps::None &&
          isSourceInput(options_, index))
        saveTemp(*module, tempName(input, "bc"));
      if (options_.stage == Stage::Link) {
        origins_.addUnit(*module, input);
        modules.push_back(std::move(module));
        names.push_back(input);
      } else if (int rc = compileAlone(*module, input)) {
        status = rc;
      }
    }
    if (!status && !dependencies_.finish())
      status = 1;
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

  static void appendAll(std::vector<std::string> &to,
                        std::vector<std::string> from) {
    for (std::string &a : from)
      to.push_back(std::move(a));
  }

  // -E: the TRaX front end is run (silently) only to learn its invocation,
  // then clang's preprocessor alone writes the text.
  int preprocessSource(size_t index) {
    const std::string &input = options_.inputs[index];
    Options sourceOpts = sourceOptions(options_, index, dependencies_);
    appendAll(sourceOpts.frontEndArgs, invocationCaptureArgs(true));
    SourceFacts facts;
    compileSource(sourceOpts, toolchain_, input, context_, facts,
                  /*syntaxOnly=*/true);
    std::unique_ptr<CapturedInvocation> captured = takeCapturedInvocation();
    if (!captured)
      return 1; // the front end reported why it did not start
    return preprocess(*captured, options_, outputName("-"),
                      options_.dependencies.enabled)
               ? 0
               : 1;
  }

  // -save-temps: <name>.<ext> in the current directory, or with =obj in -o's.
  std::string tempName(const std::string &path, const char *ext) const {
    llvm::SmallString<128> name;
    if (options_.saveTemps == SaveTemps::Obj && !options_.output.empty())
      name = llvm::sys::path::parent_path(options_.output);
    llvm::sys::path::append(name, llvm::sys::path::filename(path));
    if (llvm::StringRef(ext).contains("lto"))
      name += std::string(".") + ext; // a.out -> a.out.lto.o
    else
      llvm::sys::path::replace_extension(name, ext);
    return std::string(name);
  }

  // A kept file never replaces an output or an input of the same name (-c
  // -emit-llvm writes <input>.bc itself).
  void saveTemp(const llvm::Module &module, const std::string &path) {
    if (path == outputName("a.out") ||
        std::find(options_.inputs.begin(), options_.inputs.end(), path) !=
            options_.inputs.end())
      return;
    writeIR(module, path, false);
  }

  llvm::TargetMachine *targetMachine(bool required) {
    if (!machine_ && !machineError_.size()) {
      machine_ = createTraxTargetMachine(options_, toolchain_, machineError_);
      // A unit compiled alone (-S) lists its constructors in .init_array,
      // which libtrax_rt.a's start-up code runs, as clang and llc do (LLVM's
      // default, .ctors, is run backwards by crt code TRaX does not have).
      if (machine_)
        machine_->Options.UseInitArray = true;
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
    retargetToTrax(*program, options_.fma);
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

    bool keepTemps = options_.saveTemps != SaveTemps::None;
    std::string error;
    if (keepTemps) {
      saveTemp(*program, tempName(output, "lto.bc"));
      // Code generation changes the module: the assembly comes from a copy.
      std::unique_ptr<llvm::Module> copy = llvm::CloneModule(*program);
      if (!emitMachineCode(*copy, *machine, true, tempName(output, "lto.s"),
                           error)) {
        llvm::errs() << "trax-cc: error: " << error << "\n";
        return 1;
      }
    }
    llvm::SmallString<128> object;
    std::optional<llvm::FileRemover> removeObject;
    if (keepTemps) {
      object = tempName(output, "lto.o");
    } else if (auto ec =
                   llvm::sys::fs::createTemporaryFile("trax-cc", "o", object)) {
      llvm::errs() << "trax-cc: error: cannot create a temporary file: "
                   << ec.message() << "\n";
      return 1;
    } else {
      removeObject.emplace(object);
    }
    // trax-ld's messages name the sources, not the temporary object.
    std::vector<std::string> labels =
        origins_.linkerArgs(*program, std::string(object));
    if (!emitMachineCode(*program, *machine, false, std::string(object),
                         error)) {
      llvm::errs() << "trax-cc: error: " << error << "\n";
      return 1;
    }
    std::vector<std::string> inputs = {std::string(object)};
    inputs.insert(inputs.end(), objects.begin(), objects.end());
    return runLinker(options_, toolchain_, inputs, output, labels,
                     /*needsRuntime=*/!objects.empty());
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
  DependencyFiles dependencies_;
  ReferenceOrigins origins_;
  llvm::LLVMContext context_;
  std::unique_ptr<llvm::TargetMachine> machine_;
  std::string machineError_;
};

// --host: HostBuild.cpp's build, with what it does not do itself. The
// dependency file comes from a front-end pass of its own over the sources as a
// TRaX build sees them (the same user headers). -save-temps and -mllvm concern
// the TRaX pipeline only and are ignored.
int buildHost(const Options &options, const Toolchain &toolchain) {
  if (options.stage == Stage::Preprocess) {
    llvm::errs() << "trax-cc: error: -E preprocesses for TRaX; it cannot be "
                    "combined with --host\n";
    return 1;
  }
  if (std::find(options.inputs.begin(), options.inputs.end(), "-") !=
      options.inputs.end()) {
    llvm::errs() << "trax-cc: error: --host reads its sources twice (the TRaX "
                    "check, then the host compile): give a file, not standard "
                    "input\n";
    return 1;
  }
  if (options.dependencies.enabled) {
    std::vector<size_t> sources = sourceInputs(options);
    DependencyFiles dependencies(options, sources);
    llvm::LLVMContext context;
    for (size_t index : sources) {
      SourceFacts facts;
      compileSource(sourceOptions(options, index, dependencies), toolchain,
                    options.inputs[index], context, facts,
                    /*syntaxOnly=*/true);
      if (facts.hadErrors)
        return 1;
    }
    if (!dependencies.finish())
      return 1;
  }
  // One language for every input: the host compile takes them in one list.
  Options host = options;
  std::string language = options.inputLanguages.empty()
                             ? std::string()
                             : options.inputLanguages.front();
  for (const std::string &l : options.inputLanguages)
    if (l != language) {
      llvm::errs() << "trax-cc: error: --host takes one -x language for all "
                      "its inputs\n";
      return 1;
    }
  if (language == "c") {
    llvm::errs() << "trax-cc: error: --host compiles C++; -x c is for TRaX "
                    "builds\n";
    return 1;
  }
  if (!language.empty()) {
    host.frontEndArgs.insert(host.frontEndArgs.begin(), {"-x", language});
    host.frontEndArgs.push_back("-std=" + options.standard);
  }
  return buildForHost(host, toolchain);
}

} // namespace

int main(int argc, char **argv) {
  llvm::InitLLVM init(argc, argv);
  int exitCode = 0;
  std::optional<Options> options = parseOptions(argc, argv, exitCode);
  if (!options)
    return exitCode;
  Toolchain toolchain = findToolchain(argv[0]);
  if (options->host)
    return buildHost(*options, toolchain);
  if (!applyLLVMOptions(options->llvmArgs, toolchain))
    return 1;
  Compilation compilation(*options, toolchain);
  return compilation.run();
}
