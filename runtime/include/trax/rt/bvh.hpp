// BVH traversal over the scene in global memory (simtrax's layout,
// docs/memory-layout.md): 8-word nodes (box min, box max, child count,
// first child), 11-word triangles (p0 p1 p2, object id, material id).
// closestHit visits the nearer child first and skips every node that starts
// beyond the closest hit found so far; anyHit (shadow rays) stops at the first
// triangle it hits.
#pragma once

#include "trax/rt/box.hpp"
#include "trax/rt/triangle.hpp"

namespace trax::rt {

// The scene's node and triangle word counts (docs/memory-layout.md).
inline constexpr int bvhNodeWords = 8;
inline constexpr int triangleWords = 11;
// Pending far children during a traversal; the scene library's binned-SAH
// trees stay far shallower.
inline constexpr int bvhStackSize = 64;

// A box's entry distance carries the rounding of three operations (gamma(3)),
// so a node is skipped only when it starts beyond the closest hit by more than
// that: a triangle lying on its box's face is then never culled by an entry
// distance rounded up past it.
inline constexpr real bvhCullScale = real(1) + real(2) * gamma(3);

// The closest hit: the triangle's word address (-1 for none), t and the
// barycentric weights of its vertices 1 and 2.
struct SceneHit {
  int triangle = -1;
  real t = 0, u = 0, v = 0;
  bool found() const { return triangle >= 0; }
  int materialId() const { return loadi(triangle, 10); }
  int objectId() const { return loadi(triangle, 9); }
  Point point() const;
};

// A triangle's corners from global memory.
TRAX_ALWAYS_INLINE Point triangleVertex(int triangle, int corner) {
  int a = triangle + 3 * corner;
  return {loadf(a, 0), loadf(a, 1), loadf(a, 2)};
}

// The point at barycentric weights (u, v) of vertices 1 and 2. Use it, not
// ray.at(t), as a secondary ray's origin: its error is relative to the
// vertices' coordinates, which offsetRayOrigin's ulp offset is made for
// (ray.at(t) errs by the ulps of the ray's origin and t).
inline Point trianglePoint(int triangle, real u, real v) {
  Point p0 = triangleVertex(triangle, 0);
  return p0 + (triangleVertex(triangle, 1) - p0) * u +
         (triangleVertex(triangle, 2) - p0) * v;
}

// The unit geometric normal of a triangle (right-handed winding p0 p1 p2).
inline Vector triangleNormal(int triangle) {
  Point p0 = triangleVertex(triangle, 0);
  return (triangleVertex(triangle, 1) - p0)
      .cross(triangleVertex(triangle, 2) - p0)
      .normalized();
}

inline Point SceneHit::point() const { return trianglePoint(triangle, u, v); }

// The box and triangle tests a traversal uses: these robust ones, or
// textbook::Formulas (trax/rt/textbook.hpp) for comparison.
struct RobustFormulas {
  using BoxRay = rt::BoxRay;
  using TriangleRay = rt::TriangleRay;
  static constexpr real cullScale = bvhCullScale;
  template <class... Args> static bool box(Args &&...args) {
    return rt::intersectBox(static_cast<Args &&>(args)...);
  }
  template <class... Args> static bool triangle(Args &&...args) {
    return rt::intersectTrianglePermuted(static_cast<Args &&>(args)...);
  }
};

template <class Formulas> class BasicBvh {
  using BoxRay = typename Formulas::BoxRay;
  using TriangleRay = typename Formulas::TriangleRay;

public:
  // The tree whose root node is at `rootAddress` (GetBVH()).
  explicit BasicBvh(int rootAddress) : root_(rootAddress) {}

  // The closest triangle with t in (tMin, tMax).
  SceneHit closestHit(const Ray &ray, real tMin, real tMax) const {
    SceneHit hit;
    hit.t = tMax;
    traverse<false>(ray, tMin, hit);
    return hit;
  }

  // Whether any triangle has t in (tMin, tMax).
  bool anyHit(const Ray &ray, real tMin, real tMax) const {
    SceneHit hit;
    hit.t = tMax;
    return traverse<true>(ray, tMin, hit);
  }

private:
  // A store to word -1 faults on trax-sim and --host alike, naming the
  // address; silently dropping nodes would give wrong images.
  [[noreturn]] static void stackOverflow() {
    for (;;)
      storei(0, -1);
  }

  int nodeAddress(int index) const { return root_ + bvhNodeWords * index; }

  bool box(const BoxRay &ray, int index, real tMin, real tMax,
           real &tEnter) const {
    int a = nodeAddress(index);
    Point lo(loadf(a, 0), loadf(a, 1), loadf(a, 2));
    Point hi(loadf(a, 3), loadf(a, 4), loadf(a, 5));
    return Formulas::box(ray, lo, hi, tMin, tMax, tEnter);
  }

  // Tests a leaf's triangles; true when one was hit (hit.t shrinks to it).
  template <bool stopAtFirst>
  static bool leaf(const TriangleRay &ray, int first, int count, real tMin,
                   SceneHit &hit) {
    bool any = false;
    for (int i = 0; i < count; ++i) {
      int tri = first + triangleWords * i;
      TriangleHit h;
      // Load each corner's coordinates in the ray's axis order.
      if (Formulas::triangle(ray, loadf(tri, ray.kx), loadf(tri, ray.ky),
                             loadf(tri, ray.kz), loadf(tri, 3 + ray.kx),
                             loadf(tri, 3 + ray.ky), loadf(tri, 3 + ray.kz),
                             loadf(tri, 6 + ray.kx), loadf(tri, 6 + ray.ky),
                             loadf(tri, 6 + ray.kz), tMin, hit.t, h)) {
        hit.triangle = tri;
        hit.t = h.t;
        hit.u = h.u;
        hit.v = h.v;
        any = true;
        if (stopAtFirst)
          return true;
      }
    }
    return any;
  }

  template <bool stopAtFirst>
  bool traverse(const Ray &ray, real tMin, SceneHit &hit) const {
    BoxRay boxRay(ray);
    TriangleRay triangleRay(ray);
    real tEnter;
    if (!box(boxRay, 0, tMin, hit.t * Formulas::cullScale, tEnter))
      return false;
    int stackNode[bvhStackSize];
    real stackEnter[bvhStackSize];
    int top = 0;
    int node = 0;
    bool any = false;
    for (;;) {
      int a = nodeAddress(node);
      int count = loadi(a, 6), first = loadi(a, 7);
      if (count < 0) { // interior: children first, first + 1
        real tLeft, tRight;
        real tCull = hit.t * Formulas::cullScale;
        bool left = box(boxRay, first, tMin, tCull, tLeft);
        bool right = box(boxRay, first + 1, tMin, tCull, tRight);
        if (left && right) {
          bool leftNearer = tLeft <= tRight;
          if (top == bvhStackSize) // deeper than 64 levels: stop, loudly
            stackOverflow();
          stackNode[top] = leftNearer ? first + 1 : first;
          stackEnter[top] = leftNearer ? tRight : tLeft;
          ++top;
          node = leftNearer ? first : first + 1;
          continue;
        }
        if (left || right) {
          node = left ? first : first + 1;
          continue;
        }
      } else if (leaf<stopAtFirst>(triangleRay, first, count, tMin, hit)) {
        any = true;
        if (stopAtFirst)
          return true;
      }
      // Next: the nearest pending node that still starts before the hit.
      for (;;) {
        if (top == 0)
          return any;
        --top;
        if (stackEnter[top] <= hit.t * Formulas::cullScale)
          break;
      }
      node = stackNode[top];
    }
  }

  int root_;
};

using Bvh = BasicBvh<RobustFormulas>;

} // namespace trax::rt
