// <math.h> for TRaX code: the C library's declarations (and, in C++, libc++'s overloads) with
// the RISC-V inline assembly of the C library's machine header turned off: the front end
// compiles as riscv32 and retargets the IR to TRaX, where `fsqrt.s` in an asm string would mean
// nothing. The float functions are the runtime's (runtime/lib/cmath.cpp); the double ones are
// declared, and any use is a TRaX-rule error at the user's line.
#pragma push_macro("__riscv_flen")
#undef __riscv_flen
#include_next <math.h>
#pragma pop_macro("__riscv_flen")
