// C sources get the C library too: printf, fprintf, snprintf and sprintf read their varargs as
// the format says (ints, chars, strings, pointers, * widths), puts and putchar print, and the
// float functions of <math.h> are there. Passing a float to printf in C promotes it to double,
// which is a TRaX-rule error at the caller's line.
// RUN: trax-cc -O2 %s -o %t.o2
// RUN: trax-sim %t.o2 --tms 1 --tps 1 -q | FileCheck %s
// RUN: trax-cc -O0 %s -o %t.o0
// RUN: trax-sim %t.o0 --tms 1 --tps 1 -q | FileCheck %s
// RUN: not trax-cc -fsyntax-only -DFLOAT_ARGUMENT %s 2>&1 | FileCheck %s --check-prefix=PROMOTE
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int byValue(const void *a, const void *b) {
  return *(const int *)a - *(const int *)b;
}

void trax_main(void) {
  int n = printf("%d %5u|%-3x|%c %s %*d\n", -42, 7u, 255, 'z', "text", 4, 9);
  // CHECK: -42     7|ff |z text    9
  printf("printed %d\n", n);
  // CHECK-NEXT: printed 26
  fprintf(stderr, "to %s\n", "stderr");
  // CHECK-NEXT: to stderr
  char line[16];
  int full = snprintf(line, sizeof line, "[%08d|%s]", 1234, "abcdefghij");
  puts(line);
  // CHECK-NEXT: [00001234|abcde
  char other[32];
  sprintf(other, "%d-%d", full, (int)strlen(line));
  puts(other);
  // CHECK-NEXT: 21-15
  int v[] = {5, 1, 4, 2, 3};
  qsort(v, 5, sizeof v[0], byValue);
  printf("%d%d%d%d%d %ld %d\n", v[0], v[1], v[2], v[3], v[4], strtol("-17", 0, 10),
         (int)(sqrtf(2.0f) * 1000.0f));
  // CHECK-NEXT: 12345 -17 1414
  float inf = 1.0f / 0.0f, nan = inf - inf, small = 1e-40f;
  printf("classify %d %d %d %d %d %d\n", isnan(nan), isinf(inf) != 0, isfinite(small),
         isnormal(small), signbit(-small) != 0, fpclassify(small) == FP_SUBNORMAL);
  // CHECK-NEXT: classify 1 1 1 0 1 1
  putchar('#');
  putchar('\n');
  // CHECK-NEXT: #
#ifdef FLOAT_ARGUMENT
  float f = 0.5f;
  printf("%f\n", f);
  // PROMOTE: c-stdio.c:[[@LINE-1]]:18: error: {{.*}}'double'
#endif
}
