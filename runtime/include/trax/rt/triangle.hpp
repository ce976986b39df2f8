// Watertight ray/triangle intersection (Woop, Benthin and Wald, "Watertight
// Ray/Triangle Intersection", JCGT 2013). The vertices are moved into a
// ray-local frame (origin at the ray's origin, the largest direction axis as z,
// a shear that makes the direction (0, 0, 1)); the edge functions are then 2D
// and depend only on the two vertices of each edge, so two triangles that share
// an edge compute exactly opposite values on it and no ray passes between
// them. The paper recomputes edge functions that are exactly zero in double;
// TRaX has no double, so a zero counts as inside: a ray through a shared edge
// or vertex hits both triangles, never neither.
#pragma once

#include "trax/geometry.hpp"

namespace trax::rt {

namespace detail {
TRAX_ALWAYS_INLINE real axis(const Vector &v, int k) {
  return k == 0 ? v.x : (k == 1 ? v.y : v.z);
}
TRAX_ALWAYS_INLINE real axis(const Point &p, int k) {
  return k == 0 ? p.x : (k == 1 ? p.y : p.z);
}
} // namespace detail

// A ray prepared once for many triangle tests: the axis permutation, the shear
// and the permuted origin.
struct TriangleRay {
  int kx = 0, ky = 1, kz = 2;
  real shearX = 0, shearY = 0, shearZ = 1;
  real originX = 0, originY = 0, originZ = 0; // origin along kx, ky, kz
  TriangleRay() = default;
  explicit TriangleRay(const Ray &ray) {
    const Vector &d = ray.direction;
    real ax = trax::fabs(d.x), ay = trax::fabs(d.y), az = trax::fabs(d.z);
    kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    kx = kz == 2 ? 0 : kz + 1;
    ky = kx == 2 ? 0 : kx + 1;
    real dz = detail::axis(d, kz);
    if (dz < real(0)) { // keep the winding: swap x and y
      int swap = kx;
      kx = ky;
      ky = swap;
    }
    shearX = detail::axis(d, kx) / dz;
    shearY = detail::axis(d, ky) / dz;
    shearZ = real(1) / dz;
    originX = detail::axis(ray.origin, kx);
    originY = detail::axis(ray.origin, ky);
    originZ = detail::axis(ray.origin, kz);
  }
};

// A hit: the ray parameter and the barycentric weights of vertices 1 and 2.
struct TriangleHit {
  real t = 0, u = 0, v = 0;
};

// The core test on vertices given in the ray's permuted axes (x = kx, ...),
// not yet translated: a hit with t in (tMin, tMax) fills `hit`.
TRAX_ALWAYS_INLINE bool
intersectTrianglePermuted(const TriangleRay &r, real p0x, real p0y, real p0z,
                          real p1x, real p1y, real p1z, real p2x, real p2y,
                          real p2z, real tMin, real tMax, TriangleHit &hit) {
  // Translate to the origin, then shear x and y.
  real az = p0z - r.originZ, bz = p1z - r.originZ, cz = p2z - r.originZ;
  real ax = (p0x - r.originX) - r.shearX * az;
  real ay = (p0y - r.originY) - r.shearY * az;
  real bx = (p1x - r.originX) - r.shearX * bz;
  real by = (p1y - r.originY) - r.shearY * bz;
  real cx = (p2x - r.originX) - r.shearX * cz;
  real cy = (p2y - r.originY) - r.shearY * cz;
  // Edge functions: u is opposite vertex 0, v opposite 1, w opposite 2.
  real u = cx * by - cy * bx;
  real v = ax * cy - ay * cx;
  real w = bx * ay - by * ax;
  if ((u < real(0) || v < real(0) || w < real(0)) &&
      (u > real(0) || v > real(0) || w > real(0)))
    return false;
  real det = u + v + w;
  if (det == real(0))
    return false;
  // The range is checked on the t that is returned, so that a hit at t is
  // never also inside (tMin, t) for a shadow ray stopping at t.
  real t = u * (r.shearZ * az) + v * (r.shearZ * bz) + w * (r.shearZ * cz);
  real inverseDet = real(1) / det;
  real tHit = t * inverseDet;
  if (!(tHit > tMin && tHit < tMax))
    return false;
  hit.t = tHit;
  hit.u = v * inverseDet;
  hit.v = w * inverseDet;
  return true;
}

// The same for a triangle given by its corners.
TRAX_ALWAYS_INLINE bool intersectTriangle(const TriangleRay &r, const Point &p0,
                                          const Point &p1, const Point &p2,
                                          real tMin, real tMax,
                                          TriangleHit &hit) {
  using detail::axis;
  return intersectTrianglePermuted(
      r, axis(p0, r.kx), axis(p0, r.ky), axis(p0, r.kz), axis(p1, r.kx),
      axis(p1, r.ky), axis(p1, r.kz), axis(p2, r.kx), axis(p2, r.ky),
      axis(p2, r.kz), tMin, tMax, hit);
}

} // namespace trax::rt
