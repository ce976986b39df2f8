// trax-cc's command line, parsed clang-style (-O2, -Ifoo, -DX=1, -std=c++20,
// -Wall ...).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace trax::driver {

enum class Stage {
  Link,       // default: a TRaX executable (or a host executable with --host)
  Compile,    // -c: one bitcode object per source (whole-program optimisation
              // happens at link)
  Assembly,   // -S: TRaX assembly (with -emit-llvm: LLVM IR text)
  SyntaxOnly, // -fsyntax-only: diagnostics only
  Preprocess  // -E: the preprocessed sources, to stdout or -o
};

// -MD, -MMD and their companions: a Make-syntax dependency file written while
// compiling, as clang writes it (docs/driver.md "Dependency files").
struct DependencyOptions {
  bool enabled = false;             // -MD or -MMD
  bool systemHeaders = true;        // false with -MMD
  std::string file;                 // -MF; empty: derived from -o or the input
  std::vector<std::string> targets; // -MT as given, -MQ Make-quoted
  bool phonyTargets = false;        // -MP
};

// -save-temps[=cwd|obj]: keep the intermediate files (docs/driver.md).
enum class SaveTemps { None, Cwd, Obj };

struct Options {
  std::vector<std::string> inputs;
  // The -x language in force for each input ("c++", "c"; empty: by its
  // extension), parallel to `inputs`.
  std::vector<std::string> inputLanguages;
  std::string output;
  Stage stage = Stage::Link;
  bool emitLLVM = false;
  int optLevel = 2; // -O0..-O3; -Os/-Oz map to 2
  bool debugInfo = false;
  bool host = false;
  // --reference: a --host build in double precision (trax::real = double,
  // TRAX_REAL_DOUBLE), the reference image of docs/accuracy.md.
  bool reference = false;
  bool verbose = false;
  bool fma =
      false; // -mfma: fused multiply-add instructions (ISA feature `fma`)
  bool approxSpecial =
      false; // -fapprox-special: approximate rcp/rsqrt/div (ISA `approx`)
  bool warnMutableGlobals = true;
  bool warnByValue = true;
  std::string standard = "c++20";
  // Passed to clang as they are: -I, -D, -U, -W..., -isystem, -include,
  // -Xclang <arg>, -ffp-contract=, -fno-inline, -fno-exceptions, -fno-rtti.
  // They reach both the TRaX front end and the --host compile.
  std::vector<std::string> frontEndArgs;
  // Passed to the --host link (-l, -L) or to trax-ld.
  std::vector<std::string> linkArgs;
  DependencyOptions dependencies;
  SaveTemps saveTemps = SaveTemps::None;
  // -mllvm <arg>: LLVM options for the TRaX optimiser and backend, parsed once
  // by llvm::cl (not passed to --host builds).
  std::vector<std::string> llvmArgs;
  // -E's output options: -P (no line markers), -dM (only the macros), -dD
  // (macros and text), -C (keep comments).
  bool noLineMarkers = false;
  bool macrosOnly = false;
  bool macrosAndText = false;
  bool keepComments = false;
  // Options for the simulated/host run are not trax-cc's; kept for --help.
};

// Parses argv[1..]. On error prints "trax-cc: error: ..." and returns nullopt;
// `exitCode` is set to 0 for --help/--version (already printed) and 1
// otherwise.
std::optional<Options> parseOptions(int argc, const char *const *argv,
                                    int &exitCode);

// Make-quotes a dependency target as clang's -MQ does: '$' becomes "$$", and
// spaces, tabs and '#' are escaped with backslashes.
std::string quoteMakeTarget(const std::string &target);

std::string versionText();

} // namespace trax::driver
