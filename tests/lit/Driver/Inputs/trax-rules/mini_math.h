// A stand-in for a C library's math.h in system-header position: the
// double functions with their float versions next to them (sqrt/sqrtf,
// sin/sinf), one double function without one (hypot), and a C++-style
// promoting overload (pow(float, int) returns double, as in <cmath>).
#pragma once

extern "C" {
double sqrt(double);
float sqrtf(float);
double sin(double);
float sinf(float);
double hypot(double, double);
float powf(float, float);
}

namespace mini {
float pow(float, float);
template <class A, class B> double pow(A a, B b) { return ::sqrt(a) * b; }
using ::powf;
} // namespace mini
