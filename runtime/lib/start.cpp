// Start-up code. The simulator sets each thread's stack pointer and copies
// .data/.rodata into its local store (docs/isa.md "Executables"), so _start
// only runs the program and halts. Global constructors, if any, are called here
// by trax-cc (every thread has its own copy of the globals, so every thread
// runs them).
#include "trax.hpp"

extern "C" [[noreturn]] void _start() {
  trax_main();
  __trax_halt();
}
