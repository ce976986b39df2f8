#include "HostBuild.h"

#include "FrontEnd.h"
#include "HostGlobals.h"
#include "MathCalls.h"
#include "Toolchain.h"

#include <llvm/Bitcode/BitcodeWriter.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Module.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/FileUtilities.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Path.h>
#include <llvm/Support/Program.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/raw_ostream.h>

#include <list>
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

int run(const std::string &program, const std::vector<std::string> &args,
        bool verbose) {
  if (verbose) {
    llvm::errs() << "trax-cc: host build:";
    for (const std::string &a : args)
      llvm::errs() << ' ' << a;
    llvm::errs() << '\n';
  }
  std::vector<llvm::StringRef> refs(args.begin(), args.end());
  std::string error;
  int rc =
      llvm::sys::ExecuteAndWait(program, refs, std::nullopt, {}, 0, 0, &error);
  if (rc < 0) {
    llvm::errs() << "trax-cc: error: cannot run '" << program << "': " << error
                 << "\n";
    return 1;
  }
  return rc == 0 ? 0 : 1;
}

std::string replaceExtension(const std::string &input, const char *ext) {
  llvm::SmallString<128> name(llvm::sys::path::filename(input));
  llvm::sys::path::replace_extension(name, ext);
  return std::string(name);
}

bool prepareHostModule(const std::string &bitcode, llvm::LLVMContext &context) {
  llvm::SMDiagnostic error;
  std::unique_ptr<llvm::Module> module =
      llvm::parseIRFile(bitcode, error, context);
  if (!module) {
    error.print("trax-cc", llvm::errs());
    return false;
  }
  unsigned changes = callRuntimeForFloatMath(*module);
  // Static destructors run at the end of the TRaX thread that registered them
  // (runtime/host/HostMachine.cpp), as on TRaX, not at process exit.
  if (llvm::Function *atexit = module->getFunction("atexit")) {
    atexit->setName("trax_host_atexit");
    ++changes;
  }
  // Each TRaX thread has its own globals and runs the constructors.
  changes += giveEachThreadItsGlobals(*module);
  if (changes == 0)
    return true;
  std::error_code ec;
  llvm::raw_fd_ostream out(bitcode, ec);
  if (!ec)
    llvm::WriteBitcodeToFile(*module, out);
  out.close();
  if (ec || out.has_error()) {
    llvm::errs() << "trax-cc: error: cannot write '" << bitcode << "'\n";
    return false;
  }
  return true;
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
  // Flags of every step. The standard library is the TRaX build's (our libc++
  // configuration over LLVM's libc++ headers) over the host's C headers, so
  // that both builds run the same std::sort, <cmath> overloads and GLM.
  std::vector<std::string> common = {
      "-O" + std::to_string(options.optLevel),
      // The same arithmetic as TRaX: no contraction, unsigned char, no errno.
      "-ffp-contract=off", "-funsigned-char", "-fno-math-errno", "-DTRAX=0",
      "-DTRAX_HOST=1"};
  // Front end only: static destructors through atexit (see prepareHostModule),
  // and the include environment.
  const std::vector<std::string> includes = {
      "-fno-use-cxa-atexit", "-nostdinc++", "-isystem", toolchain.runtimeInclude, "-isystem",
      toolchain.stdOverrideInclude, "-isystem", toolchain.libcxxInclude};
  if (options.debugInfo)
    common.push_back("-g");
  // Only the host build gets double (the TRaX check above stays float).
  if (options.reference)
    common.push_back("-DTRAX_REAL_DOUBLE=1");
  // Flags the host runtime was built with that its programs need too
  // (sanitizers).
  if (auto flags = llvm::MemoryBuffer::getFile(toolchain.hostLibraryDir +
                                               "/trax/host-flags.txt")) {
    llvm::SmallVector<llvm::StringRef, 4> words;
    (*flags)->getBuffer().split(words, ' ', -1, false);
    for (llvm::StringRef w : words)
      if (!w.trim().empty())
        common.push_back(w.trim().str());
  }

  std::list<llvm::FileRemover> temporaries; // (a vector would move and delete them)
  auto temporary = [&](const char *suffix, std::string &path) {
    llvm::SmallString<128> name;
    if (auto ec = llvm::sys::fs::createTemporaryFile("trax-cc-host", suffix,
                                                     name)) {
      llvm::errs() << "trax-cc: error: cannot create a temporary file: "
                   << ec.message() << "\n";
      return false;
    }
    path = std::string(name);
    temporaries.emplace_back(path);
    return true;
  };

  std::vector<std::string> objects;
  for (const std::string &input : options.inputs) {
    llvm::StringRef ext = llvm::sys::path::extension(input);
    bool source = ext == ".cpp" || ext == ".cc" || ext == ".cxx" ||
                  ext == ".C" || ext == ".c" || ext == ".c++" || input == "-";
    if (!source) {
      objects.push_back(input);
      continue;
    }
    // 1. Front end to unoptimised IR; 2. the float math calls of the TRaX
    // build (MathCalls.h); 3. optimisation and code generation.
    std::string bitcode;
    if (!temporary("bc", bitcode))
      return 1;
    std::vector<std::string> frontEnd = {clangxx};
    frontEnd.insert(frontEnd.end(), common.begin(), common.end());
    // C sources stay C (as in the TRaX build); C++ has TRaX's -fno-exceptions
    // and -fno-rtti, so that libc++ needs none of its exception classes.
    bool isC = ext == ".c";
    bool cxxStandard = llvm::StringRef(options.standard).contains("++");
    if (isC)
      frontEnd.insert(frontEnd.end(),
                      {"-x", "c",
                       "-std=" + (cxxStandard ? std::string("c17")
                                              : options.standard)});
    else
      frontEnd.insert(frontEnd.end(), {"-std=" + options.standard,
                                       "-fno-exceptions", "-fno-rtti"});
    frontEnd.insert(frontEnd.end(), includes.begin(), includes.end());
    frontEnd.insert(frontEnd.end(), options.frontEndArgs.begin(),
                    options.frontEndArgs.end());
    frontEnd.insert(frontEnd.end(), {"-c", "-emit-llvm", "-Xclang",
                                     "-disable-llvm-passes", input, "-o",
                                     bitcode});
    if (run(clangxx, frontEnd, options.verbose))
      return 1;
    if (!prepareHostModule(bitcode, context))
      return 1;
    std::string out;
    if (options.stage == Stage::Compile || options.stage == Stage::Assembly) {
      out = options.output.empty()
                ? replaceExtension(input,
                                   options.stage == Stage::Compile ? "o" : "s")
                : options.output;
    } else if (!temporary("o", out)) {
      return 1;
    }
    std::vector<std::string> backEnd = {clangxx};
    backEnd.insert(backEnd.end(), common.begin(), common.end());
    backEnd.insert(backEnd.end(),
                   {options.stage == Stage::Assembly ? "-S" : "-c", bitcode,
                    "-o", out});
    if (run(clangxx, backEnd, options.verbose))
      return 1;
    objects.push_back(out);
  }
  if (options.stage != Stage::Link)
    return 0;

  std::vector<std::string> args = {clangxx};
  args.insert(args.end(), common.begin(), common.end());
  args.insert(args.end(), objects.begin(), objects.end());
  // The program's slot mask, for the host runtime's scene loader
  // (trax_host_slots_read, runtime/host/HostMain.cpp).
  std::optional<uint64_t> mask = traxSlotMask(options, toolchain, context);
  std::string maskSource;
  if (!mask) {
    llvm::errs() << "trax-cc: warning: no .trax.slots mask for the host "
                    "build; it builds every scene part the files allow\n";
  } else if (temporary("cpp", maskSource)) {
    std::error_code ec;
    llvm::raw_fd_ostream out(maskSource, ec);
    out << "extern \"C\" const unsigned long long trax_host_slots_read = "
        << *mask << "ull;\n";
    out.close();
    if (!ec && !out.has_error())
      args.push_back(maskSource); // (includes nothing)
  }
  // What libc++'s headers expect from its compiled library (std::sort's extern
  // instantiations, the abort handler), built with the same configuration.
  std::string libcxxParts = toolchain.hostLibraryDir + "/trax/host-libcxx.o";
  if (llvm::sys::fs::exists(libcxxParts))
    args.push_back(libcxxParts);
  args.insert(args.end(), {"-o", options.output.empty() ? "a.out"
                                                        : options.output});
  args.push_back("-L" + toolchain.hostLibraryDir);
  args.push_back("-Wl,-rpath," + toolchain.hostLibraryDir);
  args.push_back("-ltrax_host");
  for (const std::string &a : options.linkArgs)
    args.push_back(a);
  args.push_back("-lpthread");
  return run(clangxx, args, options.verbose);
}

} // namespace trax::driver
