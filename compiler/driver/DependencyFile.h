// Dependency files (-MD, -MMD, -MF, -MT, -MQ, -MP): which file each source's
// dependencies go to and under which target, named as clang names them, and
// the merge when several sources of one link share a file.
#pragma once

#include "Options.h"

#include <llvm/Support/FileUtilities.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace trax::driver {

class DependencyFiles {
public:
  // `sources` are the indices in options.inputs of the inputs the front end
  // compiles.
  DependencyFiles(const Options &options, const std::vector<size_t> &sources);

  // The front-end (clang driver) arguments that make the front end write the
  // dependencies of input `index`; empty without -MD/-MMD.
  std::vector<std::string> frontEndArgs(size_t index);

  // Writes the files that several sources share from what their front ends
  // wrote. False after a "trax-cc: error: ..." message.
  bool finish();

private:
  // One source's share of a dependency file.
  struct Part {
    size_t input;
    std::vector<std::string> targets; // Make-quoted as needed
    std::string temporary; // its front end writes here when the file is shared
  };

  const Options &options_;
  std::map<std::string, std::vector<Part>> files_; // by dependency file name
  std::vector<std::unique_ptr<llvm::FileRemover>> temporaries_;
};

} // namespace trax::driver
