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
inline constexpr float offsetOriginLimit = 1.0f / 32.0f;
inline constexpr float offsetFloatScale = 1.0f / 65536.0f;
// Ulps moved per unit of normal component.
inline constexpr float offsetIntScale = 256.0f;

TRAX_ALWAYS_INLINE float offsetCoordinate(float p, float n, float step) {
  int ulps = static_cast<int>(offsetIntScale * n);
  int bits = __builtin_bit_cast(int, p);
  // Moving the bits away from zero grows |p|; toward zero shrinks it.
  float moved = __builtin_bit_cast(float, bits + (p < 0.0f ? -ulps : ulps));
  return trax::fabs(p) < offsetOriginLimit ? p + step * n : moved;
}
} // namespace detail

// `p` moved off its surface to the side `n` points to (n: the geometric normal,
// unit length, on the side the new ray leaves from).
TRAX_ALWAYS_INLINE Point offsetRayOrigin(const Point &p, const Vector &n) {
  float largest =
      trax::fmax(trax::fabs(p.x), trax::fmax(trax::fabs(p.y), trax::fabs(p.z)));
  // 256 ulps of `largest` (2^8 x 2^-23 relative).
  float step = trax::fmax(detail::offsetFloatScale, largest * 0x1p-15f);
  return {detail::offsetCoordinate(p.x, n.x, step),
          detail::offsetCoordinate(p.y, n.y, step),
          detail::offsetCoordinate(p.z, n.z, step)};
}

} // namespace trax::rt
