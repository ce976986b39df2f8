// Where trax-cc finds its parts: the runtime headers and bitcode, the TRaX
// backend library, trax-ld, the host runtime. Looked up relative to the trax-cc
// executable, so that the build tree (build/bin, build/lib) and an installed
// tree (prefix/bin, prefix/lib) both work.
#pragma once

#include <string>

namespace trax::driver {

struct Toolchain {
  std::string binDir; // trax-cc's own directory (trax-ld lives here too)
  std::string runtimeInclude; // trax.hpp
  // The standard library of TRaX code (docs/runtime.md "Standard library"), in
  // search order: our overrides (libc++'s site configuration, C header
  // wrappers), LLVM's libc++ headers, then after clang's own headers a C
  // library's headers (TRaX only; --host uses the host's) and GLM.
  std::string stdOverrideInclude;
  std::string libcxxInclude;
  std::string cLibraryInclude;
  std::string glmInclude; // a folder holding only glm/
  std::string runtimeBitcode; // libtrax_rt.bc
  std::string backendLibrary; // libTRaX.so
  std::string hostLibraryDir; // libtrax_host.so
  std::string clangResourceDir;
  std::string clangExecutable; // for the driver's argument building and --host
};

Toolchain findToolchain(const char *argv0);

} // namespace trax::driver
