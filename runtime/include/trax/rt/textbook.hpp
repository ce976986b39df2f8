// The textbook formulations of the trax::rt routines, with the same names and
// signatures in namespace trax::rt::textbook, so that a program (or the
// accuracy sweep) can switch between them and measure what robustness buys:
// - ray/sphere: the quadratic with b^2 - 4ac, which cancels catastrophically
//   for small spheres far away and for grazing rays;
// - ray/box: the slab test without pbrt's 1 + 2 gamma(3) enlargement of the
//   far bound, and a BVH that culls nodes at exactly the closest hit;
// - ray/triangle: Moller-Trumbore ("Fast, Minimum Storage Ray/Triangle
//   Intersection", 1997) in float, whose edge tests depend on the ray's origin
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
inline constexpr float epsilon = 1e-4f;

// --- sphere ---

// Both parameters where the ray's line meets the sphere, tNear <= tFar; false
// if it misses: t = (-b -+ sqrt(b^2 - 4ac)) / 2a.
TRAX_ALWAYS_INLINE bool intersectSphereRoots(const Ray &ray,
                                             const Point &center, float radius,
                                             float &tNear, float &tFar) {
  Vector f = ray.origin - center;
  const Vector &d = ray.direction;
  float a = d.dot(d);
  float b = 2.0f * f.dot(d);
  float c = f.dot(f) - radius * radius;
  float disc = b * b - 4.0f * a * c;
  if (disc < 0.0f)
    return false;
  float root = trax::sqrt(disc);
  tNear = (-b - root) / (2.0f * a);
  tFar = (-b + root) / (2.0f * a);
  return true;
}

// The nearest parameter in (tMin, tMax) where `ray` enters or leaves the
// sphere; false if none.
TRAX_ALWAYS_INLINE bool intersectSphere(const Ray &ray, const Point &center,
                                        float radius, float tMin, float tMax,
                                        float &t) {
  float tNear, tFar;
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
TRAX_ALWAYS_INLINE bool clipSlab(float lo, float hi, float origin,
                                 float inverse, float &t0, float &t1) {
  float tNear = (lo - origin) * inverse;
  float tFar = (hi - origin) * inverse;
  if (tNear > tFar) {
    float swap = tNear;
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
                                     const Point &hi, float tMin, float tMax,
                                     float &tEnter) {
  float t0 = tMin, t1 = tMax;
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
intersectTrianglePermuted(const TriangleRay &r, float p0x, float p0y, float p0z,
                          float p1x, float p1y, float p1z, float p2x, float p2y,
                          float p2z, float tMin, float tMax, TriangleHit &hit) {
  Point p0(p0x, p0y, p0z);
  Vector e1 = Point(p1x, p1y, p1z) - p0, e2 = Point(p2x, p2y, p2z) - p0;
  Vector pv = r.direction.cross(e2);
  float det = e1.dot(pv);
  if (det == 0.0f)
    return false;
  float inverseDet = 1.0f / det;
  Vector tv = r.origin - p0;
  float u = tv.dot(pv) * inverseDet;
  if (u < 0.0f || u > 1.0f)
    return false;
  Vector qv = tv.cross(e1);
  float v = r.direction.dot(qv) * inverseDet;
  if (v < 0.0f || u + v > 1.0f)
    return false;
  float t = e2.dot(qv) * inverseDet;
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
                                          float tMin, float tMax,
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
  static constexpr float cullScale = 1.0f;
  template <class... Args> static bool box(Args &&...args) {
    return textbook::intersectBox(static_cast<Args &&>(args)...);
  }
  template <class... Args> static bool triangle(Args &&...args) {
    return textbook::intersectTrianglePermuted(static_cast<Args &&>(args)...);
  }
};
using Bvh = BasicBvh<Formulas>;

} // namespace trax::rt::textbook
