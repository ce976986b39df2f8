// Ray/axis-aligned box slab test that never lets a ray slip past a box it
// touches (Ize, "Robust BVH Ray Traversal", JCGT 2013; pbrt-v4's
// Bounds3::IntersectP): a zero direction component gives an infinite inverse
// (IEEE), and the NaN of 0 * inf (origin on a slab plane) leaves the interval
// unchanged because every comparison with NaN is false; the far bound is
// enlarged by 1 + 2 gamma(3) to cover the rounding of the three operations
// that computed it.
#pragma once

#include "trax/geometry.hpp"

namespace trax::rt {

// n u / (1 - n u), u = 2^-24 for real and 2^-53 for double (pbrt's gamma(n)):
// the relative error bound of n rounded operations.
constexpr real gamma(int n) {
  return (n * unitRoundoff) / (real(1) - n * unitRoundoff);
}

// A ray with its per-ray reciprocal direction, for many box tests.
struct BoxRay {
  Point origin;
  Vector inverseDirection;
  BoxRay() = default;
  explicit BoxRay(const Ray &ray)
      : origin(ray.origin),
        inverseDirection(real(1) / ray.direction.x, real(1) / ray.direction.y,
                         real(1) / ray.direction.z) {}
};

namespace detail {
// Narrows [t0, t1] to one slab; false when it empties.
TRAX_ALWAYS_INLINE bool clipSlab(real lo, real hi, real origin, real inverse,
                                 real &t0, real &t1) {
  real tNear = (lo - origin) * inverse;
  real tFar = (hi - origin) * inverse;
  if (tNear > tFar) {
    real swap = tNear;
    tNear = tFar;
    tFar = swap;
  }
  tFar *= real(1) + real(2) * gamma(3);
  // Written so that a NaN bound keeps the current interval.
  t0 = tNear > t0 ? tNear : t0;
  t1 = tFar < t1 ? tFar : t1;
  return t0 <= t1;
}
} // namespace detail

// Whether the ray meets the box [lo, hi] within (tMin, tMax); tEnter is where
// it enters (tMin if it starts inside).
TRAX_ALWAYS_INLINE bool intersectBox(const BoxRay &ray, const Point &lo,
                                     const Point &hi, real tMin, real tMax,
                                     real &tEnter) {
  real t0 = tMin, t1 = tMax;
  if (!detail::clipSlab(lo.x, hi.x, ray.origin.x, ray.inverseDirection.x, t0,
                        t1) ||
      !detail::clipSlab(lo.y, hi.y, ray.origin.y, ray.inverseDirection.y, t0,
                        t1) ||
      !detail::clipSlab(lo.z, hi.z, ray.origin.z, ray.inverseDirection.z, t0,
                        t1))
    return false;
  tEnter = t0;
  return true;
}

} // namespace trax::rt
