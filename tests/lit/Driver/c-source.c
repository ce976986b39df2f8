// C sources compile as C17 with the same TRaX rules.
// RUN: not trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// RUN: trax-cc -fsyntax-only -DFIXED %s
// REQUIRES: trax-cc
#ifdef FIXED
float scale = 2.0f;
#else
double scale = 2.0;
// CHECK: c-source.c:[[@LINE-1]]:1: error: variable 'scale' has type 'double': TRaX has no double-precision floats; use 'float'
// CHECK: c-source.c:[[@LINE-2]]:16: error: double-precision literal
#endif
void trax_main(void) {}
