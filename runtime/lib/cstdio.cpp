// The C library's output functions for TRaX code compiled as C (puts, putchar,
// fputs, fputc, putc, and the stdin/stdout/stderr objects they name); C++ code
// gets inline versions from <stdio.h> (runtime/std/include/stdio.h) that go
// through trax.hpp's printf. Everything goes to trax-sim's output; a TRaX
// thread has no streams of its own.
#include "trax/intrinsics.hpp"

#define TRAX_C_FUNCTION(result, cname, parameters)                             \
  extern "C" result trax_c_##cname parameters __asm__(#cname);                 \
  extern "C" result trax_c_##cname parameters

namespace {
int printString(const char *format, const char *s) {
  unsigned words[1] = {static_cast<unsigned>(
      reinterpret_cast<__UINTPTR_TYPE__>(static_cast<const void *>(s)))};
  __trax_print(format, words);
  return 0;
}
int printChar(int c) {
  unsigned words[1] = {static_cast<unsigned>(c & 255)};
  __trax_print("%c", words);
  return c & 255;
}
} // namespace

// Distinct non-null values, never dereferenced.
extern "C" void *const trax_c_stdin __asm__("stdin");
extern "C" void *const trax_c_stdout __asm__("stdout");
extern "C" void *const trax_c_stderr __asm__("stderr");
void *const trax_c_stdin = reinterpret_cast<void *>(4);
void *const trax_c_stdout = reinterpret_cast<void *>(8);
void *const trax_c_stderr = reinterpret_cast<void *>(12);

TRAX_C_FUNCTION(int, puts, (const char *s)) { return printString("%s\n", s); }
TRAX_C_FUNCTION(int, fputs, (const char *s, void *)) {
  return printString("%s", s);
}
TRAX_C_FUNCTION(int, putchar, (int c)) { return printChar(c); }
TRAX_C_FUNCTION(int, fputc, (int c, void *)) { return printChar(c); }
TRAX_C_FUNCTION(int, putc, (int c, void *)) { return printChar(c); }
