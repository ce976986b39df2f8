// The program the `debug` fuzz target runs under the debugger (fuzz/FuzzDebugger.cpp):
// calls, a loop, an array, a struct argument, a float, global memory and output, so that
// breakpoints, stepping, frames, locals and watchpoints all have something to act on.
// Rebuild: trax-cc -g -O1 fuzz/data/debug-target.cpp -o fuzz/data/debug-target.elf
#include <trax.hpp>

struct Pair {
  int a;
  float b;
};

__attribute__((noinline)) int sum(const int *values, int n) {
  int total = 0;
  for (int i = 0; i < n; ++i)
    total += values[i];
  return total;
}

__attribute__((noinline)) float scale(Pair p, float k) { return p.a * k + p.b; }

void trax_main() {
  int values[8];
  const int id = atomicinc(1);
  for (int i = 0; i < 8; ++i)
    values[i] = i * (id + 1);
  Pair p{sum(values, 8), 0.5f};
  storef(scale(p, 2.0f), loadi(TRAX_START_FB), id);
  printf("%d %f\n", p.a, scale(p, 0.25f));
}
