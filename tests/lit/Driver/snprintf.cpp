// snprintf and sprintf format into the program's own buffer, in TRaX code (at -O0 and -O2)
// and in --host builds, with the same text as C's (glibc's) printf of the float widened to
// double: exact decimal expansions, ties to even, C's truncation and return value.
// RUN: trax-cc -O0 %s -o %t.O0.trax
// RUN: trax-sim %t.O0.trax --tms 1 --tps 1 -q > %t.O0.txt
// RUN: FileCheck %s < %t.O0.txt
// RUN: trax-cc -O2 %s -o %t.O2.trax
// RUN: trax-sim %t.O2.trax --tms 1 --tps 1 -q > %t.O2.txt
// RUN: diff %t.O0.txt %t.O2.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 1 --tps 1 > %t.host.txt
// RUN: diff %t.O0.txt %t.host.txt
// A format printf refuses stops the program as printf does; so does a missing argument.
// RUN: trax-cc -O2 -DBAD_FORMAT %s -o %t.bad.trax
// RUN: not trax-sim %t.bad.trax --tms 1 --tps 1 -q 2>&1 | FileCheck %s --check-prefix=BAD
// RUN: trax-cc --host -DBAD_FORMAT %s -o %t.bad.host
// RUN: not %t.bad.host --tms 1 --tps 1 2>&1 | FileCheck %s --check-prefix=BAD
// RUN: trax-cc -O2 -DMISSING_ARGUMENT %s -o %t.missing.trax
// RUN: not trax-sim %t.missing.trax --tms 1 --tps 1 -q 2>&1 | FileCheck %s --check-prefix=MISSING
// RUN: trax-cc --host -DMISSING_ARGUMENT %s -o %t.missing.host
// RUN: not %t.missing.host --tms 1 --tps 1 2>&1 | FileCheck %s --check-prefix=MISSING-HOST
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"
#include "trax/format.hpp"

void trax_main() {
  char buffer[160];
  int n = snprintf(buffer, sizeof buffer, "%d|%5.2f|%-6s|%x|%e|%g|%c", -42, 3.14159f, "ab",
                   0xbeefu, 6.02214e23f, 1e-5f, 'z');
  printf("%s (%d)\n", buffer, n);
  // CHECK: -42| 3.14|ab    |beef|6.022140e+23|1e-05|z (42)

  // Exact digits of the float, not of a float-precision approximation.
  snprintf(buffer, sizeof buffer, "%.20f|%.30e|%a|%g", 0.1f, 3.40282347e38f, 0.1f, 1e-45f);
  printf("%s\n", buffer);
  // CHECK-NEXT: 0.10000000149011611938|3.402823466385288598117041834845e+38|0x1.99999ap-4|1.4013e-45
  snprintf(buffer, sizeof buffer, "%f", 3.40282347e38f);
  printf("%s\n", buffer);
  // CHECK-NEXT: 340282346638528859811704183484516925440.000000
  // Ties go to even.
  snprintf(buffer, sizeof buffer, "%.0f %.0f %.0f %.1f %.2e", 0.5f, 1.5f, 2.5f, 0.25f, 125.0f);
  printf("%s\n", buffer);
  // CHECK-NEXT: 0 2 2 0.2 1.25e+02

  int intMin = -2147483647 - 1;
  sprintf(buffer, "%d|%#o|%+08.3f|%.3s|%*d|%-*d|%%", intMin, 8, -1.5f, "abcdef", 6, 7, -4, 8);
  printf("%s\n", buffer);
  // CHECK-NEXT: -2147483648|010|-001.500|abc|     7|8   |%
  float inf = __builtin_inff(), nan = __builtin_nanf("");
  sprintf(buffer, "%F %E %G %A %f %e", inf, -0.0f, 1e-10f, 1.0f, nan, -nan);
  printf("%s\n", buffer);
  // CHECK-NEXT: INF -0.000000E+00 1E-10 0X1P+0 nan -nan

  // Truncation: at most size - 1 characters and a NUL; the return value is the full length.
  char small[8] = "unused";
  n = snprintf(small, sizeof small, "%s", "truncated text");
  printf("[%s] %d\n", small, n);
  // CHECK-NEXT: [truncat] 14
  n = snprintf(small, 0, "%d", 12345);
  printf("[%s] %d\n", small, n);
  // CHECK-NEXT: [truncat] 5

  // Appending in a loop, as course code builds a line.
  int used = 0;
  for (int i = 0; i < 5; ++i)
    used += snprintf(buffer + used, sizeof buffer - used, "%d:%.1f ", i, i * 0.25f);
  printf("%s| %d\n", buffer, used);
  // CHECK-NEXT: 0:0.0 1:0.2 2:0.5 3:0.8 4:1.0 | 30

#ifdef BAD_FORMAT
  snprintf(buffer, sizeof buffer, "value %q", 1);
  // BAD: unknown conversion '%q' in conversion at offset 6 (format "value %q")
#endif
#ifdef MISSING_ARGUMENT
  snprintf(buffer, sizeof buffer, "%d and %d", 1);
  // MISSING: snprintf: the format string has more conversions than arguments
  // MISSING-HOST: printf: the format string has more conversions than arguments (format "%d and %d")
#endif
}
