// Large objects passed by value go through the local-store stack: a warning with the
// const & fix-it. Small ones (up to 16 bytes) are fine.
// RUN: trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// RUN: trax-cc -fsyntax-only -Wno-trax-by-value %s 2>&1 | count 0
// REQUIRES: trax-cc
#include "trax.hpp"

float brightness(trax::Ray ray) { return ray.direction.x; }
// CHECK: diag-by-value.cpp:[[@LINE-1]]:28: warning: parameter 'ray' passes trax::Ray (24 bytes) by value: the TRaX convention is 'const trax::Ray &' (a copy goes through the small local-store stack)
// CHECK-NEXT: {{^}}    {{[0-9]+}} | float brightness(trax::Ray ray) { return ray.direction.x; }
// CHECK-NEXT: {{^}}      |                  ~~~~~~~~~ ^
// CHECK-NEXT: {{^}}      |                  const trax::Ray &

float length(trax::Vector v) { return v.length(); }
// CHECK-NOT: parameter 'v'

void trax_main() {}
// CHECK: 1 warning generated.
