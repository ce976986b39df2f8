// Source locations for errors the backend reports on inline asm (and on other
// calls that carry clang's !srcloc, such as calls to functions declared with
// `__attribute__((error))`). Clang marks each such call with !srcloc: encoded
// clang SourceLocations, one per line of the asm string, which only clang's
// SourceManager can decode, and the backend runs after the front end is gone
// (and after modules of several translation units are linked). So right after
// clang's code generation each of them is replaced by a cookie that is a hash
// of its file:line:col, and the module records the location of every cookie;
// the backend's diagnostic handler looks the cookies up.
#pragma once

#include <llvm/IR/Module.h>

#include <cstdint>
#include <string>
#include <unordered_map>

namespace clang {
class SourceManager;
}

namespace trax::driver {

struct AsmLocation {
  std::string file;
  unsigned line = 0;
  unsigned column = 0;
};

// Rewrites the !srcloc cookies of `module`, which clang has just generated with
// `sources`, and records their locations in the module.
void recordAsmLocations(llvm::Module &module,
                        const clang::SourceManager &sources);

// The locations recorded in `module` (also after linking), by cookie. (Not a
// DenseMap: a cookie from hand-written IR may be any 64-bit value, its reserved
// keys too.)
std::unordered_map<uint64_t, AsmLocation>
asmLocations(const llvm::Module &module);

} // namespace trax::driver
