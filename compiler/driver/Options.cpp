#include "Options.h"

#include <cstdio>
#include <cstring>
#include <string_view>

namespace trax::driver {

namespace {

const char *helpText =
    R"(OVERVIEW: trax-cc - the C++ compiler for TRaX (clang 19 front end, LLVM TRaX backend)

USAGE: trax-cc [options] file...

Whole program by default: the sources and the runtime are linked, internalised, inlined and
optimised together; the result is a TRaX executable for trax-sim.

OPTIONS:
  -o <file>           Write the output to <file> (default a.out, or <input>.o/.s/.ll/.bc)
  -c                  Compile only: one LLVM bitcode object per source (not ELF: trax-objdump
                      cannot read it), linked later by trax-cc
  -S                  Emit TRaX assembly (with -emit-llvm: LLVM IR text)
  -E                  Preprocess only, to stdout or -o (-P, -dM, -dD, -C as in clang)
  -emit-llvm          Emit LLVM IR (bitcode with -c, text with -S)
  -fsyntax-only       Check the sources, emit nothing
  -x <language>       Treat the inputs after it as c++ or c (-x none: by extension again);
                      needed for standard input (-)
  -O0 -O1 -O2 -O3     Optimisation level (default -O2); -Os and -Oz are -O2
  -g                  Emit DWARF debug information
  -I <dir>, -D <m>[=v], -U <m>, -isystem <dir>, -include <file>
                      As in clang
  -std=<std>          Language standard (default c++20)
  -W<warning>, -Werror, -w
                      Warnings, as in clang; trax-cc's own:
                      -Wno-trax-mutable-global, -Wno-trax-by-value
  -MD, -MMD           Write a dependency file (Make syntax) while compiling; -MMD leaves out
                      system headers (trax.hpp, the standard library)
  -MF <file>          The dependency file (default: -o's name or the input's, with .d)
  -MT <target>        The dependency file's target (default: -o, or <input>.o); -MQ <target>
                      Make-quotes it; several are allowed
  -MP                 Add a phony target for each header (Make then survives deleted headers)
  -save-temps[=cwd|obj]
                      Keep the intermediate files: <input>.ii, <input>.bc and, when linking,
                      <output>.lto.bc/.lto.s/.lto.o (in the current directory, or -o's with =obj)
  -Xclang <arg>       Pass <arg> to the clang front end (cc1)
  -mllvm <arg>        Pass <arg> to LLVM's optimiser and the TRaX backend (an llvm::cl option)
  -mfma               Use the fused multiply-add instructions (ISA feature `fma`; trax-sim --fma)
  -ffp-contract=off|on|fast
                      As in clang (default off, on with -mfma); only -mfma has instructions
                      that contraction can produce
  -fapprox-special    Allow approximate reciprocal, square-root reciprocal and divide
  -ffast-math         As in clang (reassociation, no NaN/inf/-0 guarantees, contraction);
                      approximate instructions still need -fapprox-special
  -fno-inline         As in clang: the program's functions are not inlined (whole-program
                      mode then keeps them as calls; always_inline functions and the runtime
                      still inline)
  -fno-exceptions, -fno-rtti
                      Accepted: TRaX code never has exceptions or RTTI
  --host              Build natively for this machine (debugging, reference images): the
                      program takes trax-sim's options (--width, --height, -o, ...)
  --reference         --host in double precision: trax::real is double (TRAX_REAL_DOUBLE);
                      the sources are still checked as a float TRaX build
  -v                  Show the steps (sub-commands) trax-cc runs
  --version           Show the version
  --help              Show this help
)";

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

} // namespace

std::string quoteMakeTarget(const std::string &target) {
  std::string quoted;
  for (size_t i = 0; i < target.size(); ++i) {
    char c = target[i];
    if (c == ' ' || c == '\t') {
      // The backslashes before a space are doubled so that they stay
      // backslashes, then the space itself is escaped.
      for (size_t j = i; j > 0 && target[j - 1] == '\\'; --j)
        quoted += '\\';
      quoted += '\\';
    } else if (c == '$') {
      quoted += '$';
    } else if (c == '#') {
      quoted += '\\';
    }
    quoted += c;
  }
  return quoted;
}

std::string versionText() {
  return "trax-cc version 0.1.0 (clang 19 front end, LLVM 19 TRaX "
         "backend)\nTarget: "
         "trax-unknown-elf\n";
}

std::optional<Options> parseOptions(int argc, const char *const *argv,
                                    int &exitCode) {
  Options o;
  exitCode = 1;
  std::string language; // the -x in force
  auto fail = [&](const std::string &message) -> std::optional<Options> {
    std::fprintf(stderr, "trax-cc: error: %s\n", message.c_str());
    return std::nullopt;
  };
  // Options with a separate or joined value: "-I dir" or "-Idir".
  for (int i = 1; i < argc; ++i) {
    std::string_view a = argv[i];
    auto value = [&](std::string_view flag, std::string &out) -> bool {
      if (a.size() > flag.size()) {
        out = std::string(a.substr(flag.size()));
        return true;
      }
      if (i + 1 >= argc)
        return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-help" || a == "-h") {
      std::fputs(helpText, stdout);
      exitCode = 0;
      return std::nullopt;
    } else if (a == "--version" || a == "-version") {
      std::fputs(versionText().c_str(), stdout);
      exitCode = 0;
      return std::nullopt;
    } else if (a == "-o") {
      if (i + 1 >= argc)
        return fail("argument to '-o' is missing (expected 1 value)");
      o.output = argv[++i];
    } else if (a == "-E") {
      o.stage = Stage::Preprocess;
    } else if (a == "-P") {
      o.noLineMarkers = true;
    } else if (a == "-dM") {
      o.macrosOnly = true;
    } else if (a == "-dD") {
      o.macrosAndText = true;
    } else if (a == "-C") {
      o.keepComments = true;
    } else if (a == "-x" || (startsWith(a, "-x") && a.size() > 2)) {
      if (!value("-x", v))
        return fail("argument to '-x' is missing (expected 1 value)");
      if (v == "c++" || v == "c")
        language = v;
      else if (v == "none")
        language.clear();
      else
        return fail("language not recognized: '" + v +
                    "' (trax-cc takes -x c++, -x c or -x none)");
    } else if (a == "-MD" || a == "-MMD") {
      o.dependencies.enabled = true;
      o.dependencies.systemHeaders = a == "-MD";
    } else if (a == "-MP") {
      o.dependencies.phonyTargets = true;
    } else if (a == "-MF" || a == "-MT" || a == "-MQ" ||
               ((startsWith(a, "-MF") || startsWith(a, "-MT") ||
                 startsWith(a, "-MQ")) &&
                a.size() > 3)) {
      std::string flag(a.substr(0, 3));
      if (!value(flag, v))
        return fail("argument to '" + flag + "' is missing (expected 1 value)");
      if (flag == "-MF")
        o.dependencies.file = v;
      else
        o.dependencies.targets.push_back(flag == "-MQ" ? quoteMakeTarget(v)
                                                       : v);
    } else if (a == "-M" || a == "-MM" || a == "-MG") {
      return fail("'" + std::string(a) +
                  "' is not supported: use -MD or -MMD, which write the "
                  "dependency file while compiling");
    } else if (a == "-save-temps" || a == "-save-temps=cwd" ||
               a == "--save-temps") {
      o.saveTemps = SaveTemps::Cwd;
    } else if (a == "-save-temps=obj") {
      o.saveTemps = SaveTemps::Obj;
    } else if (startsWith(a, "-save-temps=")) {
      return fail("invalid value '" + std::string(a.substr(12)) +
                  "' in '-save-temps=' (use cwd or obj)");
    } else if (a == "-Xclang" || a == "-mllvm") {
      if (i + 1 >= argc)
        return fail("argument to '" + std::string(a) +
                    "' is missing (expected 1 value)");
      if (a == "-mllvm") {
        o.llvmArgs.emplace_back(argv[++i]);
      } else {
        o.frontEndArgs.emplace_back(a);
        o.frontEndArgs.emplace_back(argv[++i]);
      }
    } else if (a == "-fno-exceptions" || a == "-fno-cxx-exceptions" ||
               a == "-fno-rtti") {
      o.frontEndArgs.emplace_back(a); // TRaX's defaults already
    } else if (a == "-fexceptions" || a == "-fcxx-exceptions") {
      return fail("'" + std::string(a) +
                  "' is not supported: TRaX has no unwinder and no heap for "
                  "exception objects, so TRaX code is always built with "
                  "-fno-exceptions (return an error value instead)");
    } else if (a == "-frtti") {
      return fail("'-frtti' is not supported: TRaX code is always built with "
                  "-fno-rtti, so typeid and dynamic_cast are unavailable (use "
                  "virtual functions instead)");
    } else if (startsWith(a, "-ffp-contract=")) {
      std::string_view mode = a.substr(14);
      if (mode != "off" && mode != "on" && mode != "fast" &&
          mode != "fast-honor-pragmas")
        return fail("invalid value '" + std::string(mode) +
                    "' in '-ffp-contract=' (use off, on or fast)");
      o.frontEndArgs.emplace_back(a);
    } else if (a == "-fno-inline" || a == "-finline" ||
               a == "-fno-inline-functions" || a == "-finline-functions") {
      o.frontEndArgs.emplace_back(a);
    } else if (a == "-c") {
      o.stage = Stage::Compile;
    } else if (a == "-S") {
      o.stage = Stage::Assembly;
    } else if (a == "-fsyntax-only") {
      o.stage = Stage::SyntaxOnly;
    } else if (a == "-emit-llvm") {
      o.emitLLVM = true;
    } else if (startsWith(a, "-O")) {
      std::string_view level = a.substr(2);
      if (level.empty() || level == "1")
        o.optLevel = 1;
      else if (level == "0" || level == "2" || level == "3")
        o.optLevel = level[0] - '0';
      else if (level == "s" || level == "z")
        o.optLevel = 2;
      else
        return fail("invalid optimisation level '" + std::string(a) +
                    "' (use -O0 to -O3)");
    } else if (a == "-g" || a == "-g2" || a == "-ggdb") {
      o.debugInfo = true;
    } else if (a == "-g0") {
      o.debugInfo = false;
    } else if (a == "--host" || a == "-host") {
      o.host = true;
    } else if (a == "--reference") {
      o.host = true;
      o.reference = true;
    } else if (a == "-v") {
      o.verbose = true;
    } else if (a == "-mfma" || a == "-ffma") {
      o.fma = true;
    } else if (a == "-mno-fma" || a == "-fno-fma") {
      o.fma = false;
    } else if (a == "-fapprox-special") {
      o.approxSpecial = true;
    } else if (a == "-fno-approx-special") {
      o.approxSpecial = false;
    } else if (startsWith(a, "-std=")) {
      o.standard = std::string(a.substr(5));
    } else if (a == "-Wno-trax-mutable-global") {
      o.warnMutableGlobals = false;
    } else if (a == "-Wno-trax-by-value") {
      o.warnByValue = false;
    } else if (a == "-Wtrax-mutable-global" || a == "-Wtrax-by-value") {
      // on by default
    } else if (startsWith(a, "-W") || a == "-w" || a == "-pedantic" ||
               a == "-Werror" || a == "-ffast-math" || a == "-fno-fast-math") {
      o.frontEndArgs.emplace_back(a);
    } else if (startsWith(a, "-I") || startsWith(a, "-D") ||
               startsWith(a, "-U")) {
      std::string flag(a.substr(0, 2));
      if (!value(flag, v))
        return fail("argument to '" + flag + "' is missing (expected 1 value)");
      o.frontEndArgs.push_back(flag + v);
    } else if (a == "-isystem" || a == "-include") {
      if (i + 1 >= argc)
        return fail("argument to '" + std::string(a) +
                    "' is missing (expected 1 value)");
      o.frontEndArgs.emplace_back(a);
      o.frontEndArgs.emplace_back(argv[++i]);
    } else if (startsWith(a, "-l") || startsWith(a, "-L")) {
      o.linkArgs.emplace_back(a);
    } else if (a == "-" || (!a.empty() && a[0] != '-')) {
      o.inputs.emplace_back(a);
      o.inputLanguages.push_back(language);
    } else {
      return fail("unknown argument: '" + std::string(a) +
                  "' (see trax-cc --help)");
    }
  }
  if (o.inputs.empty())
    return fail("no input files");
  if (!o.output.empty() && o.inputs.size() > 1 && o.stage != Stage::Link &&
      o.stage != Stage::SyntaxOnly)
    return fail("cannot specify -o when generating multiple output files");
  return o;
}

} // namespace trax::driver
