// Hello, TRaX: printf with integer, float, character and string arguments (no doubles: the
// runtime's printf passes floats as floats), and simtrax's trax_printi / trax_printf.
#include "trax.hpp"

void trax_main() {
  int id = GetThreadID();
  if (id == 0) {
    printf("Hello, TRaX! %d x %d image, pi is about %f\n", GetXRes(), GetYRes(), trax::pi);
    printf("%u in hex is 0x%x, %c%c is a %s\n", 255u, 255, 'o', 'k', "string");
    printf("%8.3f|%-6d|%e\n", 2.5f, -42, 1234.5f);
    trax_printi(-7);
    trax_printf(0.375f);
  }
  // Every thread reports once; output is kept per thread and written in thread-id order.
  if (id < 4)
    printf("thread %d on core %d\n", id, GetCoreID());
}
