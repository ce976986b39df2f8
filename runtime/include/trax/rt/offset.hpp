// Secondary-ray origins that cannot re-hit the surface they leave (Wachter and
// Binder, "A Fast and Robust Method for Avoiding Self-Intersection", Ray
// Tracing Gems ch. 6): the hit point moves along the normal by a fixed number
// of ulps, which scales with the coordinate's magnitude, so no scene-dependent
// epsilon is needed. A coordinate near zero, where its own ulps are tiny, moves
// by a float step instead: the paper's 1/65536, or 256 ulps of the point's
// largest coordinate when that is larger. The paper's constant assumes scenes
// of unit size; on a wall at x = 0 of a box 500 units wide, the intersection
// routines' rounding, relative to coordinates in the hundreds, exceeded it and
// shadow rays re-hit the wall's other triangle.
#pragma once

#include "trax/geometry.hpp"

namespace trax::rt {

namespace detail {
// Below this magnitude a coordinate moves by a float offset, not ulps.
inline constexpr real offsetOriginLimit = real(1) / real(32);
// Ulps moved per unit of normal component.
inline constexpr real offsetIntScale = 256.0f;
// The float step near zero: the paper's 1/65536 for float; for double the same
// number of double ulps at the same magnitude (2^-29 times smaller).
inline constexpr real offsetFloatScale =
    sizeof(real) == 4 ? real(1.0f / 65536.0f) : real(0x1p-45f);
// 256 ulps relative to a coordinate: 2^8 x 2^-23 (float) or 2^8 x 2^-52.
inline constexpr real offsetRelativeStep =
    sizeof(real) == 4 ? real(0x1p-15f) : real(0x1p-44f);

// The scalar's bits as a signed integer of the same size.
template <int Bytes> struct SignedBits;
template <> struct SignedBits<4> {
  using type = int;
};
template <> struct SignedBits<8> {
  using type = long long;
};
using RealBits = SignedBits<sizeof(real)>::type;

TRAX_ALWAYS_INLINE real offsetCoordinate(real p, real n, real step) {
  RealBits ulps = static_cast<RealBits>(offsetIntScale * n);
  RealBits bits = __builtin_bit_cast(RealBits, p);
  // Moving the bits away from zero grows |p|; toward zero shrinks it.
  real moved = __builtin_bit_cast(real, bits + (p < real(0) ? -ulps : ulps));
  return trax::fabs(p) < offsetOriginLimit ? p + step * n : moved;
}
} // namespace detail

// `p` moved off its surface to the side `n` points to (n: the geometric normal,
// unit length, on the side the new ray leaves from).
TRAX_ALWAYS_INLINE Point offsetRayOrigin(const Point &p, const Vector &n) {
  real largest =
      trax::fmax(trax::fabs(p.x), trax::fmax(trax::fabs(p.y), trax::fabs(p.z)));
  // 256 ulps of `largest`.
  real step = trax::fmax(detail::offsetFloatScale,
                         largest * detail::offsetRelativeStep);
  return {detail::offsetCoordinate(p.x, n.x, step),
          detail::offsetCoordinate(p.y, n.y, step),
          detail::offsetCoordinate(p.z, n.z, step)};
}

} // namespace trax::rt
