// Start-up code of programs linked from ELF objects (`trax-cc -S x.cpp; trax-as
// x.s -o x.o; trax-cc x.o`): libtrax_rt.a's _start, in place of start.cpp's,
// which only trax-cc's whole-program link uses (it adds the constructor and
// exit-function calls itself). Objects compiled one by one list their
// constructors in .init_array, which trax-ld lays out between
// __init_array_start and __init_array_end; every thread runs them, since each
// has its own copy of the globals.
#include "trax.hpp"

using Constructor = void (*)();
extern "C" const Constructor __init_array_start[];
extern "C" const Constructor __init_array_end[];
// cxxabi.cpp's runner of the atexit functions (static objects' destructors):
// weak, so that only programs that register some (and so link cxxabi.o) call
// it, as in a whole-program link.
extern "C" [[gnu::weak]] void __traxrt_run_atexit();

extern "C" [[noreturn]] void _start() {
  for (const Constructor *c = __init_array_start; c != __init_array_end; ++c)
    (*c)();
  trax_main();
  if (__traxrt_run_atexit)
    __traxrt_run_atexit();
  __trax_halt();
}
