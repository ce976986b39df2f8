// Types that hold doubles (class-template specialisations with a double argument, records
// with double fields, their aliases) are errors at the user's line, once per construct, and
// never at a line inside the system header that defines them. The same diagnostics on the
// syntax-only and the full (-c) path; --implicit-check-not makes each list exact.
// Inputs/trax-rules/mini_vec.hpp stands in for GLM (a system header via -isystem); the GLM
// prefix runs the real one.
// RUN: not trax-cc -fsyntax-only -Wno-trax-mutable-global -Wno-trax-by-value -isystem %S/Inputs/trax-rules -DDECLS %s 2>&1 \
// RUN:   | FileCheck %s --check-prefix=DECL --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -c -Wno-trax-mutable-global -Wno-trax-by-value -isystem %S/Inputs/trax-rules -DDECLS %s -o %t.o 2>&1 \
// RUN:   | FileCheck %s --check-prefix=DECL --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -fsyntax-only -Wno-trax-mutable-global -Wno-trax-by-value -isystem %S/Inputs/trax-rules -DEXPRS %s 2>&1 \
// RUN:   | FileCheck %s --check-prefix=EXPR --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -c -Wno-trax-mutable-global -Wno-trax-by-value -isystem %S/Inputs/trax-rules -DEXPRS %s -o %t.o 2>&1 \
// RUN:   | FileCheck %s --check-prefix=EXPR --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -fsyntax-only -Wno-trax-mutable-global -Wno-trax-by-value -DREAL_GLM %s 2>&1 \
// RUN:   | FileCheck %s --check-prefix=GLM --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -c -Wno-trax-mutable-global -Wno-trax-by-value -DREAL_GLM %s -o %t.o 2>&1 \
// RUN:   | FileCheck %s --check-prefix=GLM --implicit-check-not=error: --implicit-check-not=warning:
// Float code with the same headers has no diagnostic at all.
// RUN: trax-cc -c -isystem %S/Inputs/trax-rules -DFLOAT_ONLY %s -o %t.o 2>&1 | count 0
// REQUIRES: trax-cc

#ifdef DECLS
#include <mini_vec.hpp>

mini::dvec3 a;
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'a' has type 'mini::dvec3' (aka 'tvec3<double>'): TRaX has no double-precision floats; use 'float'
mini::tvec3<double> b; // one error, not a second one for the template argument
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'b' has type 'mini::tvec3<double>'
mini::tvec3<float> fine;
using Mine = mini::tvec3<double>;
// DECL: diag-double-templates.cpp:[[@LINE-1]]:14: error: type alias 'Mine' names 'mini::tvec3<double>': TRaX has no double-precision floats; use 'float'
Mine c; // the alias answers for it
typedef double Real;
// DECL: diag-double-templates.cpp:[[@LINE-1]]:9: error: type alias 'Real' names 'double'
// DECL-NEXT: {{^}} {{ *}}[[@LINE-2]] | typedef double Real;
// DECL-NEXT: {{^}}      |         ^~~~~~
// DECL-NEXT: {{^}}      |         float
Real r = 1;      // neither the variable nor the conversion to Real: the alias is reported
Real rr = r * 2;
mini::Sample s;
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 's' has type 'mini::Sample'
mini::Samples ss; // through an array field
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'ss' has type 'mini::Samples'
mini::Weighted w; // through a base
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'w' has type 'mini::Weighted'
mini::Box<mini::Box<double>> nested;
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'nested' has type 'mini::Box<mini::Box<double>>'
mini::Box<Real> covered;
mini::Box<float> floats;

struct Hit {
  mini::dvec3 normal;
  // DECL: diag-double-templates.cpp:[[@LINE-1]]:3: error: field 'normal' has type 'mini::dvec3'
  float t;
};
Hit hit; // the user's record: its field is reported, not each use of it
float facing(const Hit &h) { return (float)mini::dot(h.normal, h.normal); }

template <class T> struct Pair {
  T first, second;
};
Pair<double> p; // the user's template: the argument is the construct
// DECL: diag-double-templates.cpp:[[@LINE-1]]:6: error: template argument 'double': TRaX has no double-precision floats; use 'float'
// DECL-NEXT: {{^}} {{ *}}[[@LINE-2]] | Pair<double> p;
// DECL-NEXT: {{^}}      |      ^~~~~~
// DECL-NEXT: {{^}}      |      float
Pair<float> pf;

struct Offset : mini::dvec3 {};
// DECL: diag-double-templates.cpp:[[@LINE-1]]:17: error: base class 'mini::dvec3' (aka 'tvec3<double>'): TRaX has no double-precision floats; use 'float'
Offset o;

mini::dvec3 twice(mini::dvec3 v);
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: return type of 'twice' has type 'mini::dvec3'
// DECL: diag-double-templates.cpp:[[@LINE-2]]:19: error: parameter 'v' has type 'mini::dvec3'
const mini::dvec3 &ref = a;
// DECL: diag-double-templates.cpp:[[@LINE-1]]:7: error: variable 'ref' has type 'const mini::dvec3 &'
mini::dvec3 *vectors[4];
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'vectors' has type 'mini::dvec3 *[4]'
float (*callback)(mini::dvec3); // once, not again for the parameter inside
// DECL: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'callback' has type 'float (*)(mini::dvec3)'
#endif

#ifdef EXPRS
#include <mini_vec.hpp>

float user(const mini::vec3 &f) {
  auto u = mini::unitX(); // reported at the call that brings the double, not at 'auto'
  // EXPR: diag-double-templates.cpp:[[@LINE-1]]:12: error: call to 'mini::unitX' returns 'dvec3' (aka 'tvec3<double>'): TRaX has no double-precision floats; call a function on 'float'
  auto t = mini::dvec3(1.0f); // the temporary; not also its argument's conversion
  // EXPR: diag-double-templates.cpp:[[@LINE-1]]:12: error: this temporary has type 'mini::dvec3' (aka 'tvec3<double>'): TRaX has no double-precision floats; use 'float'
  auto t3 = mini::dvec3(1, 2, f.x);
  // EXPR: diag-double-templates.cpp:[[@LINE-1]]:13: error: this temporary has type 'mini::dvec3'
  float l = mini::length(mini::origin()); // at the source, not again at length()
  // EXPR: diag-double-templates.cpp:[[@LINE-1]]:26: error: call to 'mini::origin' returns 'dvec3'
  float q = (float)mini::pi;
  // EXPR: diag-double-templates.cpp:[[@LINE-1]]:20: error: 'mini::pi' has type 'const double': TRaX has no double-precision floats; use 'float'
  float z = mini::Box<double>{}.value; // the temporary, not its template argument
  // EXPR: diag-double-templates.cpp:[[@LINE-1]]:13: error: this temporary has type 'mini::Box<double>'
  float k = mini::length(u) + t.x + t3.y; // u, t, t3 are reported where they got the double
  float w = mini::length(mini::dvec3(2.0)); // the written type and the literal: two mistakes
  // EXPR: diag-double-templates.cpp:[[@LINE-1]]:26: error: this temporary has type 'mini::dvec3'
  // EXPR: diag-double-templates.cpp:[[@LINE-2]]:38: error: double-precision literal
  auto scale = [](float x) -> double { return x; };
  // EXPR: diag-double-templates.cpp:[[@LINE-1]]:31: error: return type of 'lambda' has type 'double'
  float none = mini::dotOfUnits() + mini::length(f * 2.0f); // floats only
  return l + q + z + k + w + (float)scale(1.0f) + none;
}
#endif

#ifdef REAL_GLM
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

glm::dvec3 gd;
// GLM: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'gd' has type 'glm::dvec3' (aka 'vec<3, double, defaultp>'): TRaX has no double-precision floats; use 'float'
glm::vec<3, double> gv;
// GLM: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'gv' has type 'glm::vec<3, double>'
glm::dmat4 gm(1.0f); // not also the conversion of 1.0f to the matrix's double
// GLM: diag-double-templates.cpp:[[@LINE-1]]:1: error: variable 'gm' has type 'glm::dmat4' (aka 'mat<4, 4, double, defaultp>')
struct Sphere {
  glm::dvec3 center;
  // GLM: diag-double-templates.cpp:[[@LINE-1]]:3: error: field 'center' has type 'glm::dvec3'
  float radius;
};

float glmUses(const glm::vec3 &v, const Sphere &s) {
  float a = glm::length(glm::dvec3(v));
  // GLM: diag-double-templates.cpp:[[@LINE-1]]:25: error: this temporary has type 'glm::dvec3' (aka 'vec<3, double, defaultp>')
  auto d = glm::dot(s.center, s.center); // the field is reported
  glm::mat4 m = glm::translate(glm::mat4(1.0f), v);
  return a + float(d) + m[0][0] + glm::length(v);
}
#endif

#ifdef FLOAT_ONLY
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <mini_vec.hpp>

float floats(const glm::vec3 &v, const mini::vec3 &w) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), v);
  auto n = glm::normalize(v * 2.0f);
  return m[3][0] + n.x + mini::length(w * 0.5f) + mini::dotOfUnits();
}
#endif
