// Prints the brightness its header defines; the test edits the header and expects the new value.
#include "trax.hpp"

#include "brightness.h"

void trax_main() {
  if (GetThreadID() == 0)
    printf("brightness %d\n", brightness());
}
