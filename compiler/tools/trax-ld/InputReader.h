// Reads TRaX ELF32 relocatable objects and static archives into the linker's
// model, checking every header, index and offset so that a truncated or
// corrupted file gets a located error.
#pragma once

#include "Diagnostics.h"
#include "Model.h"

#include <memory>
#include <vector>

namespace traxld {

// One command-line input: an object, or the members of an archive (not yet
// included).
struct InputGroup {
  bool IsArchive = false;
  std::unique_ptr<llvm::MemoryBuffer>
      Buffer; // owns the bytes every object points into
  std::vector<std::unique_ptr<ObjectFile>> Objects;
};

// Reads Path; on failure reports the error and returns false.
bool readInputFile(const std::string &Path, InputGroup &Group,
                   Diagnostics &Diag);

} // namespace traxld
