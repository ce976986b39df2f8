// The C++ that course code uses. What TRaX cannot do (exceptions, RTTI, thread-local storage,
// deleting an object: there is no heap) is an error at the user's line saying why, on the
// syntax-only and the full path; the rest (virtual functions, pure virtual functions and
// virtual destructors, static and local-static objects with constructors and destructors,
// = default and = delete, lambdas passed to templates) is not refused: it compiles, links,
// runs on trax-sim and prints what --host prints. Mutable statics get the usual warning.
// RUN: not trax-cc -fsyntax-only -Wno-trax-mutable-global -Xclang -fdiagnostics-parseable-fixits -DREFUSED %s 2>&1 \
// RUN:   | FileCheck %s --check-prefixes=REFUSED,FIXIT --implicit-check-not=error: --implicit-check-not=warning:
// RUN: not trax-cc -c -Wno-trax-mutable-global -DREFUSED %s -o %t.o 2>&1 \
// RUN:   | FileCheck %s --check-prefix=REFUSED --implicit-check-not=error: --implicit-check-not=warning:
// RUN: trax-cc -fsyntax-only %s 2>&1 | FileCheck %s --check-prefix=ALLOWED --implicit-check-not=error: --implicit-check-not=warning:
// RUN: trax-cc %s -o %t.trax 2>&1 | FileCheck %s --check-prefix=ALLOWED --implicit-check-not=error: --implicit-check-not=warning:
// RUN: trax-sim %t.trax --tms 1 --tps 2 -q > %t.sim.txt
// RUN: FileCheck %s --check-prefix=OUTPUT < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host 2>/dev/null
// RUN: %t.host --tms 1 --tps 2 > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"

#include <algorithm>

struct Shape {
  virtual ~Shape() = default;
  virtual float area() const = 0;
};
struct Square : Shape {
  float side;
  explicit Square(float s) : side(s) {}
  float area() const override { return side * side; }
};

#ifdef REFUSED
// Clang reports the exceptions and RTTI errors while it parses, the TRaX rules after it.
int parse(int x) {
  try {
    if (x < 0)
      throw x;
    // REFUSED: diag-cxx-features.cpp:[[@LINE-1]]:7: error: 'throw': TRaX has no exceptions; return an error value or std::optional
    // REFUSED: diag-cxx-features.cpp:[[@LINE-4]]:3: error: 'try': TRaX has no exceptions; return an error value or std::optional
  } catch (int) {
    return 0;
  }
  return x;
}

float refused(Shape &s) {
  Square *square = dynamic_cast<Square *>(&s);
  // REFUSED: diag-cxx-features.cpp:[[@LINE-1]]:20: error: 'dynamic_cast': TRaX has no run-time type information; use virtual functions or a type tag
  bool same = typeid(s) == typeid(Square);
  // REFUSED: diag-cxx-features.cpp:[[@LINE-1]]:15: error: 'typeid': TRaX has no run-time type information; use virtual functions or a type tag
  // REFUSED: diag-cxx-features.cpp:[[@LINE-2]]:28: error: 'typeid'
  Shape *owned = &s;
  delete owned; // a virtual destructor is fine, deleting is not: there is no heap
  // REFUSED: diag-cxx-features.cpp:[[@LINE-1]]:3: error: 'delete': TRaX has no heap
  return square && same ? 1.0f : 0.0f;
}

thread_local int calls = 0;
// REFUSED: diag-cxx-features.cpp:[[@LINE-1]]:18: error: thread-local variable 'calls': TRaX has no thread-local storage; every TRaX thread already has its own copy of each global, so drop 'thread_local'
// FIXIT: fix-it:"{{.*}}diag-cxx-features.cpp":{[[@LINE-2]]:1-[[@LINE-2]]:14}:""
#endif

struct Counter {
  int count;
  Counter() : count(5) {}
  ~Counter() { count = 0; }
};
Counter constructed; // a global with a constructor and a destructor
// ALLOWED: diag-cxx-features.cpp:[[@LINE-1]]:9: warning: mutable global variable 'constructed'

struct Token {
  Token() = default;
  Token(const Token &) = delete;
  Token &operator=(const Token &) = delete;
  int value = 3;
};

template <class F> float apply(F f, float x) { return f(x); }

int nextId() {
  static Counter ids; // a local static with a constructor and a destructor
  // ALLOWED: diag-cxx-features.cpp:[[@LINE-1]]:18: warning: mutable static variable 'ids'
  return ++ids.count;
}

void trax_main() {
  // One thread: --host threads share the mutable statics (docs/runtime.md).
  if (GetThreadID() != 0 || GetCoreID() != 0)
    return;
  Square square(3.0f);
  const Shape &shape = square;
  Token token;
  int keys[4] = {3, 1, 2, 0};
  std::sort(keys, keys + 4, [](int a, int b) { return a > b; });
  float doubled = apply([](float v) { return v * 2.0f; }, shape.area());
  int first = nextId();
  int second = nextId();
  printf("%d %d %d %d %d %d\n", (int)doubled, first, second, constructed.count, token.value,
         keys[0]);
  // OUTPUT: 18 6 7 5 3 3
}
