// Ray/sphere intersection, numerically improved (Haines et al., "Precision
// Improvements for Ray/Sphere Intersection", Ray Tracing Gems ch. 7): the
// discriminant is computed as r^2 - |f - (f.d/d.d) d|^2 (f = O - C), which
// does not cancel catastrophically for small spheres far away, and the roots
// come from q = b' + sign(b') sqrt(disc) (b' = -f.d), t0 = c/q, t1 = q/a,
// which avoids subtracting nearly equal numbers.
#pragma once

#include "trax/geometry.hpp"

namespace trax::rt {

// Both parameters where the ray's line meets the sphere, tNear <= tFar; false
// if it misses.
TRAX_ALWAYS_INLINE bool intersectSphereRoots(const Ray &ray,
                                             const Point &center, real radius,
                                             real &tNear, real &tFar) {
  Vector f = ray.origin - center;
  const Vector &d = ray.direction;
  real a = d.dot(d);
  real bHalf = -f.dot(d);
  real c = f.dot(f) - radius * radius;
  Vector closest = f + d * (bHalf / a); // f minus its projection on d
  real disc = radius * radius - closest.dot(closest);
  if (!(disc >= real(0)))
    return false;
  real q = bHalf + trax::copysign(trax::sqrt(a * disc), bHalf);
  real t0 = c / q, t1 = q / a;
  if (q == real(0)) // the ray starts at the centre's projection on a tangent
    t0 = t1 = real(0);
  tNear = trax::fmin(t0, t1);
  tFar = trax::fmax(t0, t1);
  return true;
}

// The nearest parameter in (tMin, tMax) where `ray` enters or leaves the
// sphere; false if none.
TRAX_ALWAYS_INLINE bool intersectSphere(const Ray &ray, const Point &center,
                                        real radius, real tMin, real tMax,
                                        real &t) {
  real tNear, tFar;
  if (!intersectSphereRoots(ray, center, radius, tNear, tFar))
    return false;
  if (tNear > tMin && tNear < tMax) {
    t = tNear;
    return true;
  }
  if (tFar > tMin && tFar < tMax) {
    t = tFar;
    return true;
  }
  return false;
}

} // namespace trax::rt
