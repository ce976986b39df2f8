// The profiler's known program: a hot loop in hot() (with mix() inlined into it) called from
// trax_main, and a cold part. Line numbers are checked by the tests in ..: keep them.
#include <trax.hpp>

__attribute__((always_inline)) inline int mix(int s, int i) {
  return (s ^ (i * 40503)) + (s >> 3); // line 6: the inlined hot line
}

__attribute__((noinline)) int hot(int n) {
  int s = 1;
  for (int i = 0; i < n; ++i) // line 11: the loop
    s = mix(s, i);            // line 12
  return s;
}

__attribute__((noinline)) int cold(int x) { return x * 3 + 1; } // line 16

void trax_main() {
  int id = atomicinc(0);
  printf("%d\n", cold(id) + hot(2000));
}
