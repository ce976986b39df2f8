// <stdio.h> for TRaX code. C++: printf is trax.hpp's (a variadic template, so
// floats print without the double that C's varargs would promote them to),
// snprintf and sprintf format into a buffer in TRaX code (trax/format.hpp), and
// puts, putchar, fputs, fputc, putc and fprintf print through printf (a TRaX
// thread has no streams: everything goes to trax-sim's output, or the --host
// program's). The C library's own declarations of those names are renamed out
// of the way. C: the C library's declarations, served by runtime/lib/cstdio.cpp.
#ifndef TRAX_STD_STDIO_H
#define TRAX_STD_STDIO_H

#ifdef __cplusplus
#define printf __traxlibc_printf
#define sprintf __traxlibc_sprintf
#define snprintf __traxlibc_snprintf
#define fprintf __traxlibc_fprintf
#define puts __traxlibc_puts
#define fputs __traxlibc_fputs
#define fputc __traxlibc_fputc
#define putc __traxlibc_putc
#define putchar __traxlibc_putchar
#endif

#include_next <stdio.h>

#ifdef __cplusplus
#undef printf
#undef sprintf
#undef snprintf
#undef fprintf
#undef puts
#undef fputs
#undef fputc
#undef putc
#undef putchar

#include "trax/print.hpp"
#if __has_include("trax/format.hpp")
#include "trax/format.hpp"
#endif

inline int puts(const char *s) { return printf("%s\n", s); }
inline int fputs(const char *s, FILE *) { return printf("%s", s); }
inline int putchar(int c) {
  printf("%c", c);
  return c & 255;
}
inline int fputc(int c, FILE *) { return putchar(c); }
inline int putc(int c, FILE *) { return putchar(c); }
template <class... Args>
inline int fprintf(FILE *, const char *format, const Args &...args) {
  return printf(format, args...);
}
#endif // __cplusplus

#endif // TRAX_STD_STDIO_H
