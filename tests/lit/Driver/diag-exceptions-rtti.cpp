// Exceptions and RTTI do not exist on TRaX: clang rejects them (-fno-exceptions, -fno-rtti).
// RUN: not trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// REQUIRES: trax-cc
#include "trax.hpp"

struct Shape {
  virtual ~Shape() = default;
};
struct Circle : Shape {};

void trax_main() {
  try {
    // CHECK: diag-exceptions-rtti.cpp:[[@LINE-1]]:3: error: cannot use 'try' with exceptions disabled
    throw 1;
  } catch (int) {
  }
  Circle c;
  Shape &s = c;
  Circle *p = dynamic_cast<Circle *>(&s);
  // CHECK: diag-exceptions-rtti.cpp:[[@LINE-1]]:15: error: use of dynamic_cast requires -frtti
  (void)p;
}
