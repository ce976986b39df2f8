// Calls in the user's code that return a double are errors at the call, with the float
// function as fix-it where one is declared next to the double one. The float argument's
// conversion to the double parameter is not reported again (the call is the one mistake;
// the fix-it removes both). A float next to the double result in an arithmetic expression
// is still its own conversion error, as in `x * 0.5` (diag-double.cpp).
// Inputs/trax-rules/mini_math.h stands in for a C library's math.h (a system header); the
// REAL prefix runs <cmath>, <math.h> and <numbers> of the TRaX standard library.
// RUN: not trax-cc -fsyntax-only -Xclang -fdiagnostics-parseable-fixits -isystem %S/Inputs/trax-rules -DMINI %s 2>&1 \
// RUN:   | FileCheck %s --check-prefixes=MINI,MINIFIX --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -c -isystem %S/Inputs/trax-rules -DMINI %s -o %t.o 2>&1 \
// RUN:   | FileCheck %s --check-prefix=MINI --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -fsyntax-only -Xclang -fdiagnostics-parseable-fixits -DREAL %s 2>&1 \
// RUN:   | FileCheck %s --check-prefixes=REAL,REALFIX --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -c -DREAL %s -o %t.o 2>&1 \
// RUN:   | FileCheck %s --check-prefix=REAL --implicit-check-not=error: --implicit-check-not=warning:
// printf of a double: print.hpp's static_assert, whose note chain ends at the user's call.
// RUN: not trax-cc -fsyntax-only -DPRINTF %s 2>&1 | FileCheck %s --check-prefix=PRINTF
// REQUIRES: trax-cc

#ifdef MINI
#include <mini_math.h>

float calls(float x) {
  float a = sqrt(x);
  // MINI: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'sqrt' returns 'double': TRaX has no double-precision floats; call 'sqrtf'
  // MINI-NEXT: {{^}} {{ *}}[[@LINE-2]] | float a = sqrt(x);
  // MINI-NEXT: {{^}}      |             ^~~~~~~
  // MINI-NEXT: {{^}}      |             sqrtf
  // MINIFIX-NEXT: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-5]]:13-[[@LINE-5]]:17}:"sqrtf"
  float b = sin(x) + x;
  // MINI: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'sin' returns 'double': TRaX has no double-precision floats; call 'sinf'
  // MINIFIX: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-2]]:13-[[@LINE-2]]:16}:"sinf"
  // MINI: diag-double-calls.cpp:[[@LINE-3]]:22: error: implicit conversion from 'float' to 'double'
  float c = hypot(x, 1.0f); // no hypotf declared: no fix-it
  // MINI: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'hypot' returns 'double': TRaX has no double-precision floats; call a function on 'float'
  // MINIFIX-NOT: fix-it:
  float d = mini::pow(x, 2); // the promoting template, as std::pow(float, int)
  // MINI: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'mini::pow' returns 'double': TRaX has no double-precision floats; an integer argument selects the double version: call 'powf', or pass float arguments
  // MINIFIX: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-2]]:19-[[@LINE-2]]:22}:"powf"
  double e = sqrt(x); // two mistakes, two fix-its
  // MINI: diag-double-calls.cpp:[[@LINE-1]]:3: error: variable 'e' has type 'double'
  // MINIFIX: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-2]]:3-[[@LINE-2]]:9}:"float"
  // MINI: diag-double-calls.cpp:[[@LINE-3]]:14: error: call to 'sqrt' returns 'double'
  // MINIFIX: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-4]]:14-[[@LINE-4]]:18}:"sqrtf"
  float f = sqrt(2.0f * 3); // the literal is fine: float; the call is the error
  // MINI: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'sqrt' returns 'double'
  float g = sqrt(2.0); // one version: the call and the literal are both errors
  // MINI: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'sqrt' returns 'double'
  // MINIFIX: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-2]]:13-[[@LINE-2]]:17}:"sqrtf"
  // MINI: diag-double-calls.cpp:[[@LINE-3]]:18: error: double-precision literal
  // MINIFIX: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-4]]:21-[[@LINE-4]]:21}:"f"
  float fine = sqrtf(x) + sinf(x) + mini::pow(x, 2.0f) + powf(x, 2);
  return a + b + c + d + float(e) + f + g + fine;
}
#endif

#ifdef REAL
#include <cfloat>
#include <cmath>
#include <math.h>
#include <numbers>

float calls(float x, int n) {
  float a = std::pow(x, 2);
  // REAL: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'std::pow' returns 'double': TRaX has no double-precision floats; an integer argument selects the double version: call 'powf', or pass float arguments
  // REAL-NEXT: {{^}} {{ *}}[[@LINE-2]] | float a = std::pow(x, 2);
  // REAL-NEXT: {{^}}      |             ^~~~~~~~~~~~~~
  // REAL-NEXT: {{^}}      |                  powf
  // REALFIX-NEXT: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-5]]:18-[[@LINE-5]]:21}:"powf"
  float b = std::sqrt(n);
  // REAL: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'std::sqrt' returns 'double': TRaX has no double-precision floats; an integer argument selects the double version: call 'sqrtf', or pass float arguments
  // REALFIX: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-2]]:18-[[@LINE-2]]:22}:"sqrtf"
  float c = sin(n);
  // REAL: diag-double-calls.cpp:[[@LINE-1]]:13: error: call to 'sin' returns 'double'
  // REALFIX: fix-it:"{{.*}}diag-double-calls.cpp":{[[@LINE-2]]:13-[[@LINE-2]]:16}:"sinf"
  float d = std::numbers::pi;
  // REAL: diag-double-calls.cpp:[[@LINE-1]]:13: error: 'std::numbers::pi' has type 'const double': TRaX has no double-precision floats; use 'float'
  float e = DBL_EPSILON; // the system macro's literal, at the user's line
  // REAL: diag-double-calls.cpp:[[@LINE-1]]:13: error: double-precision literal
  float g = std::sqrt(2.0); // the literal chose the double overload: the literal's error only
  // REAL: diag-double-calls.cpp:[[@LINE-1]]:23: error: double-precision literal
  // Float arguments choose the float overloads of <cmath> and <math.h>: no error.
  float fine = std::pow(x, 2.0f) + std::sqrt(x) + sqrt(x) + sinf(x) + std::abs(x) +
               std::numbers::pi_v<float> + std::floor(x) + fmaxf(x, 1.0f);
  return a + b + c + d + e + g + fine;
}
#endif

#ifdef PRINTF
#include "trax.hpp"

void show(float x) {
  // The static_assert fires while clang instantiates (before the TRaX rules run); its
  // last note is the user's call.
  // PRINTF: print.hpp:{{[0-9]+}}:{{[0-9]+}}: error: static assertion failed due to requirement 'alwaysFalse<double>': printf: TRaX has no double; pass a float (add the 'f' suffix to literals)
  // PRINTF: print.hpp:{{[0-9]+}}:{{[0-9]+}}: note: in instantiation of function template specialization 'trax::detail::putWord<double>' requested here
  // PRINTF: diag-double-calls.cpp:[[@LINE+4]]:3: note: in instantiation of function template specialization 'printf<double>' requested here
  // PRINTF: diag-double-calls.cpp:[[@LINE+2]]:3: error: variable 'twice' has type 'double'
  // PRINTF: 2 errors generated.
  double twice = x * 2;
  printf("%f\n", twice);
}
#endif
