// trax-cc's command line, parsed clang-style (-O2, -Ifoo, -DX=1, -std=c++20,
// -Wall ...).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace trax::driver {

enum class Stage {
  Link,      // default: a TRaX executable (or a host executable with --host)
  Compile,   // -c: one bitcode object per source (whole-program optimisation
             // happens at link)
  Assembly,  // -S: TRaX assembly (with -emit-llvm: LLVM IR text)
  SyntaxOnly // -fsyntax-only: diagnostics only
};

struct Options {
  std::vector<std::string> inputs;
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
  // Passed to clang as they are: -I, -D, -U, -W..., -isystem, -include.
  std::vector<std::string> frontEndArgs;
  // Passed to the --host link (-l, -L) or to trax-ld.
  std::vector<std::string> linkArgs;
  // Options for the simulated/host run are not trax-cc's; kept for --help.
};

// Parses argv[1..]. On error prints "trax-cc: error: ..." and returns nullopt;
// `exitCode` is set to 0 for --help/--version (already printed) and 1
// otherwise.
std::optional<Options> parseOptions(int argc, const char *const *argv,
                                    int &exitCode);

std::string versionText();

} // namespace trax::driver
