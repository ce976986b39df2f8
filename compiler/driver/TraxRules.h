// TRaX's source rules, checked on the clang AST and reported as clang
// diagnostics at the user's line (file:line:col, caret, fix-it), never inside
// a system header: no double or long double anywhere (literals, conversions,
// declared types, types that hold doubles such as glm::dvec3, calls that
// return doubles, with the float function as fix-it), no heap, no
// thread_local, a trax_main, and warnings for mutable globals (one copy per
// thread) and large objects passed by value. Exceptions and RTTI are rejected
// by clang itself (-fno-exceptions, -fno-rtti); its errors are reworded to
// say what TRaX lacks.
#pragma once

#include "FrontEnd.h"

#include <clang/AST/ASTConsumer.h>
#include <clang/Frontend/CompilerInstance.h>

#include <memory>

namespace trax::driver {

struct RuleOptions {
  bool warnMutableGlobals = true;
  bool warnByValue = true;
  bool expectTraxMain = false; // this translation unit is the whole program
  unsigned byValueLimitBytes = 16;
};

// Also installs, on `compiler`'s diagnostics, the TRaX wording of clang's
// exception and RTTI errors.
std::unique_ptr<clang::ASTConsumer>
createTraxRulesConsumer(clang::CompilerInstance &compiler,
                        const RuleOptions &options, SourceFacts &facts);

} // namespace trax::driver
