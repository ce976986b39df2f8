#include "Toolchain.h"

#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Path.h>

namespace trax::driver {

namespace {
std::string firstExisting(std::initializer_list<std::string> candidates) {
  for (const std::string &c : candidates)
    if (llvm::sys::fs::exists(c))
      return c;
  return *candidates.begin();
}
} // namespace

Toolchain findToolchain(const char *argv0) {
  static int anchor;
  std::string exe = llvm::sys::fs::getMainExecutable(argv0, &anchor);
  Toolchain t;
  t.binDir = std::string(llvm::sys::path::parent_path(exe));
  std::string prefix = std::string(llvm::sys::path::parent_path(t.binDir));
  t.runtimeInclude = firstExisting(
      {prefix + "/include/trax-runtime", TRAX_SOURCE_RUNTIME_INCLUDE});
  t.stdOverrideInclude =
      firstExisting({prefix + "/include/trax-runtime/std",
                     TRAX_SOURCE_RUNTIME_INCLUDE "/../std/include"});
  t.libcxxInclude = TRAX_LIBCXX_INCLUDE;
  t.cLibraryInclude = TRAX_C_LIBRARY_INCLUDE;
  t.glmInclude = firstExisting({prefix + "/lib/trax/glm-include",
                                TRAX_BUILD_GLM_INCLUDE});
  t.runtimeBitcode = prefix + "/lib/trax/libtrax_rt.bc";
  t.backendLibrary = prefix + "/lib/libTRaX.so";
  t.hostLibraryDir = prefix + "/lib";
  t.clangResourceDir = TRAX_CLANG_RESOURCE_DIR;
  t.clangExecutable = TRAX_CLANG_EXECUTABLE;
  return t;
}

} // namespace trax::driver
