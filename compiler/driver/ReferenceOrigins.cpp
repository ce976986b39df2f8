#include "ReferenceOrigins.h"

#include <llvm/IR/GlobalValue.h>
#include <llvm/Support/Path.h>

#include <algorithm>

namespace trax::driver {

namespace {

std::string joined(const std::vector<std::string> &names) {
  std::string text;
  for (size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return text;
}

// Symbols an object file would refer to: declarations, without LLVM's
// intrinsics and TRaX's operations (__trax_*), which become instructions.
bool isExternalReference(const llvm::GlobalValue &g) {
  return g.isDeclaration() && !g.getName().empty() && !g.use_empty() &&
         !g.getName().starts_with("llvm.") &&
         !g.getName().starts_with("__trax_");
}

} // namespace

void ReferenceOrigins::addUnit(const llvm::Module &unit,
                               const std::string &name) {
  // A bitcode object from `trax-cc -c` still knows its source.
  std::string label = name;
  llvm::StringRef source = unit.getSourceFileName();
  if (!source.empty() && source != name &&
      llvm::sys::path::extension(name) != llvm::sys::path::extension(source))
    label = name + " (from " + source.str() + ")";
  units_.push_back(label);
  for (const llvm::GlobalValue &g : unit.global_values())
    if (isExternalReference(g)) {
      auto &units = referencedBy_[g.getName().str()];
      if (std::find(units.begin(), units.end(), label) == units.end())
        units.push_back(label);
    }
}

std::vector<std::string>
ReferenceOrigins::linkerArgs(const llvm::Module &program,
                             const std::string &object) const {
  std::vector<std::string> args;
  std::string inputs =
      units_.size() == 1 ? units_.front() : "the program of " + joined(units_);
  args.push_back("--input-label=" + object + "=" + inputs);
  for (const llvm::GlobalValue &g : program.global_values()) {
    if (!isExternalReference(g))
      continue;
    auto found = referencedBy_.find(g.getName().str());
    // Not from an input: the runtime or the optimiser introduced it.
    std::string origin = found == referencedBy_.end()
                             ? "the TRaX runtime (linked into " + inputs + ")"
                             : joined(found->second);
    args.push_back("--reference-origin=" + g.getName().str() + "=" + origin);
  }
  return args;
}

} // namespace trax::driver
