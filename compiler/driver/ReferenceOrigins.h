// Which input references each symbol a whole program leaves undefined, so that
// trax-ld's errors name the sources ("undefined symbol 'operator delete(void*,
// unsigned int)' referenced from shape.cpp") instead of trax-cc's temporary
// object.
#pragma once

#include <llvm/IR/Module.h>

#include <map>
#include <string>
#include <vector>

namespace trax::driver {

class ReferenceOrigins {
public:
  // Records what `unit` (named `name` on the command line) refers to without
  // defining it; call before the units are linked.
  void addUnit(const llvm::Module &unit, const std::string &name);

  // trax-ld arguments for the linked, optimised `program` in `object`:
  // --reference-origin for each symbol it still declares, and --input-label
  // naming the object after the inputs.
  std::vector<std::string> linkerArgs(const llvm::Module &program,
                                      const std::string &object) const;

private:
  std::map<std::string, std::vector<std::string>> referencedBy_;
  std::vector<std::string> units_;
};

} // namespace trax::driver
