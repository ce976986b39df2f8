// TRaX's source rules, checked on the clang AST and reported as clang
// diagnostics (file:line:col, caret, fix-it): no double or long double
// anywhere, no heap, a trax_main, and warnings for mutable globals (one copy
// per thread) and large objects passed by value. Exceptions and RTTI are
// rejected by clang itself (-fno-exceptions, -fno-rtti).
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

std::unique_ptr<clang::ASTConsumer>
createTraxRulesConsumer(clang::CompilerInstance &compiler,
                        const RuleOptions &options, SourceFacts &facts);

} // namespace trax::driver
