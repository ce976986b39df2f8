// trax::real, the scalar of the modern API's geometry (Vector, Point, Color,
// Ray, Camera) and of the trax::rt ray-tracing headers: float normally (TRaX
// has no double), double in a reference build (`trax-cc --reference`, which
// defines TRAX_REAL_DOUBLE on a --host build). The same program then renders
// the same scene with the same algorithms in double precision, and its image is
// the reference that float renders are measured against (docs/accuracy.md).
// Scene data in global memory stays float and is widened where it is loaded.
#pragma once

#include "trax/math.hpp"

#if defined(TRAX_REAL_DOUBLE) && !defined(TRAX_HOST)
#error "TRAX_REAL_DOUBLE (a double-precision reference) builds only with --host"
#endif

namespace trax {

#ifdef TRAX_REAL_DOUBLE
using real = double;
#else
using real = float;
#endif

#ifdef TRAX_REAL_DOUBLE
// pi in the scalar's precision.
inline constexpr real realPi = 3.14159265358979323846;
// The unit roundoff, half an ulp of 1: 2^-53 for double, 2^-24 for float.
inline constexpr real unitRoundoff = 0x1p-53;
#else
inline constexpr real realPi = 3.14159265358979323846f;
inline constexpr real unitRoundoff = 0x1p-24f;
#endif

#ifdef TRAX_REAL_DOUBLE
// Double overloads of the math library for reference builds, as constrained
// templates: a call with a double argument picks them over the float
// functions without being ambiguous (fmin(double, float) included), and a call
// with only floats or integers still gets the float function.
namespace detail {
template <class... T>
concept AnyDouble = (__is_same(T, double) || ...);
} // namespace detail

#define TRAX_REAL_UNARY(name, builtin)                                         \
  template <class T>                                                           \
    requires detail::AnyDouble<T>                                              \
  TRAX_ALWAYS_INLINE double name(T x) {                                        \
    return builtin(x);                                                         \
  }
#define TRAX_REAL_BINARY(name, builtin)                                        \
  template <class A, class B>                                                  \
    requires detail::AnyDouble<A, B>                                           \
  TRAX_ALWAYS_INLINE double name(A a, B b) {                                   \
    return builtin(static_cast<double>(a), static_cast<double>(b));            \
  }
TRAX_REAL_UNARY(sqrt, __builtin_sqrt)
TRAX_REAL_UNARY(fabs, __builtin_fabs)
TRAX_REAL_UNARY(floor, __builtin_floor)
TRAX_REAL_UNARY(ceil, __builtin_ceil)
TRAX_REAL_UNARY(trunc, __builtin_trunc)
TRAX_REAL_UNARY(round, __builtin_round)
TRAX_REAL_UNARY(sin, __builtin_sin)
TRAX_REAL_UNARY(cos, __builtin_cos)
TRAX_REAL_UNARY(tan, __builtin_tan)
TRAX_REAL_UNARY(asin, __builtin_asin)
TRAX_REAL_UNARY(acos, __builtin_acos)
TRAX_REAL_UNARY(atan, __builtin_atan)
TRAX_REAL_UNARY(exp, __builtin_exp)
TRAX_REAL_UNARY(exp2, __builtin_exp2)
TRAX_REAL_UNARY(log, __builtin_log)
TRAX_REAL_UNARY(log2, __builtin_log2)
TRAX_REAL_UNARY(log10, __builtin_log10)
TRAX_REAL_BINARY(fmin, __builtin_fmin)
TRAX_REAL_BINARY(fmax, __builtin_fmax)
TRAX_REAL_BINARY(copysign, __builtin_copysign)
TRAX_REAL_BINARY(fmod, __builtin_fmod)
TRAX_REAL_BINARY(atan2, __builtin_atan2)
TRAX_REAL_BINARY(pow, __builtin_pow)
#undef TRAX_REAL_UNARY
#undef TRAX_REAL_BINARY

template <class T>
  requires detail::AnyDouble<T>
TRAX_ALWAYS_INLINE double rsqrt(T x) {
  return 1.0 / __builtin_sqrt(x);
}
template <class X, class L, class H>
  requires detail::AnyDouble<X, L, H>
TRAX_ALWAYS_INLINE double clamp(X x, L lo, H hi) {
  return fmin(fmax(static_cast<double>(x), static_cast<double>(lo)),
              static_cast<double>(hi));
}
#endif // TRAX_REAL_DOUBLE

} // namespace trax
