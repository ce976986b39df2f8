// Exceptions and RTTI do not exist on TRaX: clang rejects them (-fno-exceptions, -fno-rtti),
// in TRaX's words (TraxRules.cpp).
// RUN: not trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// REQUIRES: trax-cc
#include "trax.hpp"

struct Shape {
  virtual ~Shape() = default;
};
struct Circle : Shape {};

void trax_main() {
  try {
    // CHECK: diag-exceptions-rtti.cpp:[[@LINE-1]]:3: error: 'try': TRaX has no exceptions; return an error value or std::optional
    throw 1;
  } catch (int) {
  }
  Circle c;
  Shape &s = c;
  Circle *p = dynamic_cast<Circle *>(&s);
  // CHECK: diag-exceptions-rtti.cpp:[[@LINE-1]]:15: error: 'dynamic_cast': TRaX has no run-time type information; use virtual functions or a type tag
  (void)p;
}
