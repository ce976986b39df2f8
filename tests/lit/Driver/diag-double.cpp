// Every double is an error at its source location, with the fix-it clang users expect.
// RUN: not trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// REQUIRES: trax-cc
#include "trax.hpp"

double twice(double x) { return x * 2.0f; }
// CHECK: diag-double.cpp:[[@LINE-1]]:1: error: return type of 'twice' has type 'double': TRaX has no double-precision floats; use 'float'
// CHECK-NEXT: {{^}}    {{[0-9]+}} | double twice(double x) { return x * 2.0f; }
// CHECK-NEXT: {{^}}      | ^~~~~~
// CHECK-NEXT: {{^}}      | float
// CHECK: diag-double.cpp:[[@LINE-5]]:14: error: parameter 'x' has type 'double'

float half(float x) { return x * 0.5; }
// CHECK: diag-double.cpp:[[@LINE-1]]:30: error: implicit conversion from 'float' to 'double': TRaX has no double-precision floats; keep the value a 'float'
// CHECK: diag-double.cpp:[[@LINE-2]]:34: error: double-precision literal: TRaX has only single-precision floats; add the 'f' suffix
// CHECK-NEXT: {{^}}   {{[0-9]+}} | float half(float x) { return x * 0.5; }
// CHECK-NEXT: {{^}}      |                                  ^
// CHECK-NEXT: {{^}}      |                                     f

struct Sample {
  long double weight;
  // CHECK: diag-double.cpp:[[@LINE-1]]:3: error: field 'weight' has type 'long double': TRaX has no long double; use 'float'
  double *values;
  // CHECK: diag-double.cpp:[[@LINE-1]]:3: error: field 'values' has type 'double *'
};

float widen(int i) { return (float)(double)i; }
// CHECK: diag-double.cpp:[[@LINE-1]]:36: error: explicit conversion from 'int' to 'double'

float longLiteral() { return 1.0L; }
// CHECK: diag-double.cpp:[[@LINE-1]]:30: error: long double literal

void trax_main() {
  float ok = 1.5f * 2; // floats and ints are fine
  (void)ok;
}
// CHECK-NOT: error
// CHECK: errors generated.
