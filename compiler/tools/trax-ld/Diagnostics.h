// Error reporting for trax-ld: every message names the tool, and the link fails
// (non-zero exit) when any error was reported, after as many errors as possible
// were shown.
#pragma once

#include "llvm/Demangle/Demangle.h"
#include "llvm/Support/Error.h"
#include "llvm/Support/raw_ostream.h"

#include <string>

namespace traxld {

// A symbol as messages show it: C++ names demangled ('_ZdlPvj' is
// 'operator delete(void*, unsigned int)'), C names as they are.
inline std::string displayName(llvm::StringRef Symbol) {
  return llvm::demangle(Symbol);
}

class Diagnostics {
public:
  void error(const llvm::Twine &Message) {
    llvm::errs() << "trax-ld: error: " << Message << "\n";
    ++Errors;
  }
  void warning(const llvm::Twine &Message) {
    llvm::errs() << "trax-ld: warning: " << Message << "\n";
  }
  // Reports an llvm::Error with the file it came from; returns true if there
  // was one.
  bool check(llvm::Error E, const llvm::Twine &Where) {
    if (!E)
      return false;
    error(Where + ": " + llvm::toString(std::move(E)));
    return true;
  }
  unsigned errorCount() const { return Errors; }

private:
  unsigned Errors = 0;
};

} // namespace traxld
