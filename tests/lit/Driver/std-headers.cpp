// The standard library of TRaX code (docs/runtime.md "Standard library"): every supported C
// and C++ header compiles with no extra flags, a use of each runs on trax-sim at -O0 and -O2,
// and the --host build prints the same bytes (the static destructor included: it runs when the
// thread that constructed it finishes, on both).
// RUN: trax-cc -O2 %s -o %t.o2
// RUN: trax-sim %t.o2 --tms 1 --tps 2 -q > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc -O0 %s -o %t.o0
// RUN: trax-sim %t.o0 --tms 1 --tps 2 -q | FileCheck %s
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 1 --tps 2 > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include <assert.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cfloat>
#include <climits>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <new>
#include <numbers>
#include <numeric>
#include <optional>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

#include "trax.hpp"

namespace {

struct Hit {
  float t;
  int id;
};

std::optional<Hit> closest(std::span<const float> ts) {
  std::optional<Hit> best;
  for (size_t i = 0; i < ts.size(); ++i)
    if (ts[i] > 0.0f && (!best || ts[i] < best->t))
      best = Hit{ts[i], static_cast<int>(i)};
  return best;
}

template <std::integral T> constexpr T twice(T x) { return x + x; }

int compareInts(const void *a, const void *b) {
  return *static_cast<const int *>(a) - *static_cast<const int *>(b);
}

// Static object with a constructor and a destructor (atexit).
struct Announcer {
  int id;
  explicit Announcer(int i) : id(i) {}
  ~Announcer() { printf("destroyed %d\n", id); }
};

} // namespace

void trax_main() {
  if (atomicinc(0) != 0)
    return;
  static Announcer announcer(7);
  // <algorithm>, <array>, <numeric>, <functional>, <iterator>
  std::array<int, 6> a = {5, 3, 9, 1, 4, 2};
  std::sort(a.begin(), a.end());
  std::array<float, 4> f = {2.5f, -1.0f, 0.5f, 3.0f};
  std::sort(f.begin(), f.end(), std::greater<float>());
  int sum = std::accumulate(a.begin(), a.end(), 0);
  auto big = std::count_if(a.begin(), a.end(), [](int x) { return x > 3; });
  printf("sorted %d %d %d %d %d %d sum %d big %d\n", a[0], a[1], a[2], a[3], a[4],
         a[5], sum, static_cast<int>(big));
  // CHECK: sorted 1 2 3 4 5 9 sum 24 big 3
  printf("greater %f %f %f %f dist %d\n", f[0], f[1], f[2], f[3],
         static_cast<int>(std::distance(f.begin(), f.end())));
  // CHECK-NEXT: greater 3.000000 2.500000 0.500000 -1.000000 dist 4
  // <cmath>, <math.h>, <numbers>
  float x = 0.75f;
  printf("math %f %f %f %f %f %f\n", std::sqrt(x), std::sin(x), cosf(x), std::pow(x, 2.0f),
         std::floor(-x), std::numbers::pi_v<float>);
  // CHECK-NEXT: math 0.866025 0.681639 0.731689 0.562500 -1.000000 3.141593
  printf("hypot %f atan2 %f fmod %f isnan %d\n", std::hypot(3.0f, 4.0f), atan2f(1.0f, 1.0f),
         std::fmod(7.5f, 2.0f), static_cast<int>(std::isnan(x)));
  // CHECK-NEXT: hypot 5.000000 atan2 0.785398 fmod 1.500000 isnan 0
  // M_PI & co are there in C++20 too, as floats (TRaX has no double).
  float turn = 2 * M_PI;
  printf("turn %f sqrt2 %f\n", turn, M_SQRT2);
  // CHECK-NEXT: turn 6.283185 sqrt2 1.414214
  // <limits>, <climits>, <cfloat>, <cstdint>, <bit>, <type_traits>, <concepts>
  printf("limits %d %d %e %u %d %d\n", std::numeric_limits<int>::max(), INT_MIN, FLT_MAX,
         static_cast<unsigned>(UINT32_MAX), std::popcount(0xf0u), twice(21));
  // CHECK-NEXT: limits 2147483647 -2147483648 3.402823e+38 4294967295 4 42
  static_assert(std::is_same_v<std::common_type_t<int, float>, float>);
  // <optional>, <span>, <tuple>, <utility>
  const float ts[] = {4.0f, -2.0f, 1.5f, 3.0f};
  std::optional<Hit> hit = closest(ts);
  auto [t, id] = std::make_tuple(hit->t, hit->id);
  std::pair<int, int> p = std::minmax(8, 3);
  printf("closest %f at %d minmax %d %d\n", t, id, p.first, p.second);
  // CHECK-NEXT: closest 1.500000 at 2 minmax 3 8
  // <cstdlib>: qsort, bsearch, abs, div, strtol, atoi; <cstring>
  int v[] = {42, 7, 19, 3, 28, 11, 5, 16, 1, 33, 24, 9, 14};
  qsort(v, 13, sizeof(int), compareInts);
  int key = 19;
  int *found = static_cast<int *>(bsearch(&key, v, 13, sizeof(int), compareInts));
  std::div_t d = std::div(17, 5);
  char text[32];
  strcpy(text, "trax");
  strcat(text, "-sim");
  printf("qsort %d %d %d found %d abs %d div %d %d strtol %d atoi %d len %d cmp %d\n", v[0],
         v[6], v[12], static_cast<int>(found - v), abs(-12), d.quot, d.rem,
         static_cast<int>(strtol("-0x1f", nullptr, 16)), atoi("  123x"),
         static_cast<int>(strlen(text)), strcmp(text, "trax") > 0);
  // CHECK-NEXT: qsort 1 14 42 found 8 abs 12 div 3 2 strtol -31 atoi 123 len 8 cmp 1
  // <cstdio>: snprintf into a buffer, puts, putchar
  char line[40];
  int n = snprintf(line, sizeof line, "[%5.2f|%-4d|%s]", 3.14159f, 42, text);
  puts(line);
  // CHECK-NEXT: [ 3.14|42  |trax-sim]
  printf("n %d\n", n);
  // CHECK-NEXT: n 21
  putchar('!');
  putchar('\n');
  // CHECK-NEXT: !
  // <new>: placement new; <cassert>: a passing assert
  alignas(Hit) unsigned char storage[sizeof(Hit)];
  Hit *placed = new (storage) Hit{2.0f, 3};
  assert(placed->id == 3);
  // <functional>'s std::function and <variant>'s std::visit (--host too: no exception classes)
  std::function<int(int)> square = [](int k) { return k * k; };
  std::variant<int, float> shape = 2.5f;
  float visited = std::visit([](auto value) { return static_cast<float>(value) * 2.0f; }, shape);
  printf("function %d variant %f index %d\n", square(7), visited, static_cast<int>(shape.index()));
  // CHECK-NEXT: function 49 variant 5.000000 index 1
  // simtrax's min/max stay exact for integers
  printf("min %d max %d mixed %f\n", min(16777217, 16777219), max(-3, 2), min(1, 0.5f));
  // CHECK-NEXT: min 16777217 max 2 mixed 0.500000
  // CHECK-NEXT: destroyed 7
}
