// The textbook formulations of the trax::rt routines, with the same names and
// signatures in namespace trax::rt::textbook, so that a program (or the
// accuracy sweep) can switch between them and measure what robustness buys:
// - ray/sphere: the quadratic with b^2 - 4ac, which cancels catastrophically
//   for small spheres far away and for grazing rays;
// - ray/box: the slab test without pbrt's 1 + 2 gamma(3) enlargement of the
//   far bound, and a BVH that culls nodes at exactly the closest hit;
// - ray/triangle: Moller-Trumbore ("Fast, Minimum Storage Ray/Triangle
//   Intersection", 1997), whose edge tests depend on the ray's origin
//   and the third vertex, so rays can pass between triangles sharing an edge;
// - secondary rays: a fixed epsilon (simtrax's --epsilon default, 1e-4) along
//   the normal, or as t_min, whatever the scene's scale.
// tests/stress counts how often each of these fails where the robust one does
// not (docs/accuracy.md, "Numerical stress tests").
#pragma once

#include "trax/rt/bvh.hpp"

namespace trax::rt::textbook {

// The scene-independent epsilon of textbook ray tracers (simtrax's default
// EPSILON slot): the offset of secondary-ray origins, or their t_min.
#ifndef TRAX_RT_EPSILON
#define TRAX_RT_EPSILON 1e-4f // a float literal: TRaX has no double
#endif
inline constexpr real epsilon = static_cast<real>(TRAX_RT_EPSILON);

// --- sphere ---

// Both parameters where the ray's line meets the sphere, tNear <= tFar; false
// if it misses: t = (-b -+ sqrt(b^2 - 4ac)) / 2a.
TRAX_ALWAYS_INLINE bool intersectSphereRoots(const Ray &ray,
                                             const Point &center, real radius,
                                             real &tNear, real &tFar) {
  Vector f = ray.origin - center;
  const Vector &d = ray.direction;
  real a = d.dot(d);
  real b = real(2) * f.dot(d);
  real c = f.dot(f) - radius * radius;
  real disc = b * b - real(4) * a * c;
  if (disc < real(0))
    return false;
  real root = trax::sqrt(disc);
  tNear = (-b - root) / (real(2) * a);
  tFar = (-b + root) / (real(2) * a);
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

// --- box ---

using rt::BoxRay;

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
  t0 = tNear > t0 ? tNear : t0;
  t1 = tFar < t1 ? tFar : t1;
  return t0 <= t1;
}
} // namespace detail

// Whether the ray meets the box [lo, hi] within (tMin, tMax); tEnter is where
// it enters. The slabs' far bounds are used as rounded.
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

// --- triangle ---

// Moller-Trumbore needs the ray itself; the axis order stays x, y, z, so
// callers that load vertices in the ray's axis order (the BVH's leaves) load
// them as they are.
struct TriangleRay {
  int kx = 0, ky = 1, kz = 2;
  Point origin;
  Vector direction;
  TriangleRay() = default;
  explicit TriangleRay(const Ray &ray)
      : origin(ray.origin), direction(ray.direction) {}
};

using rt::TriangleHit;

// Moller-Trumbore on vertices given in the ray's axis order (x, y, z here): a
// hit with t in (tMin, tMax) fills `hit` (u, v: the weights of vertices 1, 2).
// Only an exactly zero determinant is rejected (the paper's 1e-6 would also
// reject every triangle smaller than about 1e-3).
TRAX_ALWAYS_INLINE bool
intersectTrianglePermuted(const TriangleRay &r, real p0x, real p0y, real p0z,
                          real p1x, real p1y, real p1z, real p2x, real p2y,
                          real p2z, real tMin, real tMax, TriangleHit &hit) {
  Point p0(p0x, p0y, p0z);
  Vector e1 = Point(p1x, p1y, p1z) - p0, e2 = Point(p2x, p2y, p2z) - p0;
  Vector pv = r.direction.cross(e2);
  real det = e1.dot(pv);
  if (det == real(0))
    return false;
  real inverseDet = real(1) / det;
  Vector tv = r.origin - p0;
  real u = tv.dot(pv) * inverseDet;
  if (u < real(0) || u > real(1))
    return false;
  Vector qv = tv.cross(e1);
  real v = r.direction.dot(qv) * inverseDet;
  if (v < real(0) || u + v > real(1))
    return false;
  real t = e2.dot(qv) * inverseDet;
  if (!(t > tMin && t < tMax))
    return false;
  hit.t = t;
  hit.u = u;
  hit.v = v;
  return true;
}

// The same for a triangle given by its corners.
TRAX_ALWAYS_INLINE bool intersectTriangle(const TriangleRay &r, const Point &p0,
                                          const Point &p1, const Point &p2,
                                          real tMin, real tMax,
                                          TriangleHit &hit) {
  return intersectTrianglePermuted(r, p0.x, p0.y, p0.z, p1.x, p1.y, p1.z, p2.x,
                                   p2.y, p2.z, tMin, tMax, hit);
}

// --- secondary-ray origins ---

// `p` moved by a fixed epsilon along `n` (the unit geometric normal on the
// side the new ray leaves from): too little far from the origin, too much in
// small scenes.
TRAX_ALWAYS_INLINE Point offsetRayOrigin(const Point &p, const Vector &n) {
  return p + n * epsilon;
}

// --- BVH ---

// The traversal of rt::Bvh on the textbook box and triangle tests, culling
// nodes that start beyond the closest hit as rounded.
struct Formulas {
  using BoxRay = textbook::BoxRay;
  using TriangleRay = textbook::TriangleRay;
  static constexpr real cullScale = real(1);
  template <class... Args> static bool box(Args &&...args) {
    return textbook::intersectBox(static_cast<Args &&>(args)...);
  }
  template <class... Args> static bool triangle(Args &&...args) {
    return textbook::intersectTrianglePermuted(static_cast<Args &&>(args)...);
  }
};
using Bvh = BasicBvh<Formulas>;

} // namespace trax::rt::textbook
