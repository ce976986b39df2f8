// The runtime's ray/sphere, ray/box, ray/triangle and ray-offset routines on
// the host, against known answers and double-precision references.
#include "trax/intersect.hpp"
#include "RtTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace trax::test;

namespace {

Vector unit(float x, float y, float z) {
  double l = std::sqrt(double(x) * x + double(y) * y + double(z) * z);
  return {float(x / l), float(y / l), float(z / l)};
}

// --- sphere ---

TEST(Sphere, KnownHitsAndMisses) {
  Ray ray{Point(0, 0, -5), Vector(0, 0, 1)};
  float t = 0;
  ASSERT_TRUE(rt::intersectSphere(ray, Point(0, 0, 0), 1.0f, 0.0f, inf, t));
  EXPECT_EQ(t, 4.0f);
  float tNear, tFar;
  ASSERT_TRUE(rt::intersectSphereRoots(ray, Point(0, 0, 0), 1.0f, tNear, tFar));
  EXPECT_EQ(tNear, 4.0f);
  EXPECT_EQ(tFar, 6.0f);
  // From inside, the exit; beyond tMax, nothing; beside it, nothing.
  ASSERT_TRUE(rt::intersectSphere(Ray{Point(0, 0, 0), Vector(0, 1, 0)},
                                  Point(0, 0, 0), 2.0f, 0.0f, inf, t));
  EXPECT_EQ(t, 2.0f);
  EXPECT_FALSE(rt::intersectSphere(ray, Point(0, 0, 0), 1.0f, 0.0f, 3.9f, t));
  EXPECT_FALSE(rt::intersectSphere(Ray{Point(0, 1.01f, -5), Vector(0, 0, 1)},
                                   Point(0, 0, 0), 1.0f, 0.0f, inf, t));
  // Behind the origin: no hit for t > 0.
  EXPECT_FALSE(rt::intersectSphere(Ray{Point(0, 0, 5), Vector(0, 0, 1)},
                                   Point(0, 0, 0), 1.0f, 0.0f, inf, t));
  // Unnormalised direction: t is in units of the direction.
  ASSERT_TRUE(rt::intersectSphere(Ray{Point(0, 0, -5), Vector(0, 0, 2)},
                                  Point(0, 0, 0), 1.0f, 0.0f, inf, t));
  EXPECT_EQ(t, 2.0f);
}

// A small sphere far away: the textbook b^2 - 4ac cancels to noise there; the
// improved form stays within a few ulps of the double answer.
TEST(Sphere, SmallFarSphereIsAccurate) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> jitter(-0.9f, 0.9f);
  const float radius = 0.01f;
  const Point center(3.0f, -2.0f, 20000.0f);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    Point target(center.x + radius * jitter(rng),
                 center.y + radius * jitter(rng), center.z);
    Ray ray{Point(0, 0, 0), unit(target.x, target.y, target.z)};
    float t;
    if (!rt::intersectSphere(ray, center, radius, 0.0f, inf, t))
      continue;
    ++hits;
    // Double reference from the same float inputs.
    double fx = -double(center.x), fy = -double(center.y),
           fz = -double(center.z);
    double dx = ray.direction.x, dy = ray.direction.y, dz = ray.direction.z;
    double a = dx * dx + dy * dy + dz * dz, b = -(fx * dx + fy * dy + fz * dz);
    double c = fx * fx + fy * fy + fz * fz - double(radius) * radius;
    double disc = b * b - a * c;
    ASSERT_GE(disc, 0.0) << "float found a hit that double does not";
    double exact = (b - std::sqrt(disc)) / a;
    EXPECT_NEAR(t, exact, 8 * 0.002) << "ray " << i; // ulp(20000) ~ 0.002
  }
  // Targets inside 0.9 r of the centre's projection (|jitter| < 0.9 each way,
  // so some fall outside the disc): most rays hit.
  EXPECT_GT(hits, 1000);
}

// --- box ---

TEST(Box, HitsMissesAndZeroDirectionComponents) {
  const Point lo(0, 0, 0), hi(1, 1, 1);
  float t;
  rt::BoxRay straight(Ray{Point(-1, 0.5f, 0.5f), Vector(1, 0, 0)});
  ASSERT_TRUE(rt::intersectBox(straight, lo, hi, 0.0f, inf, t));
  EXPECT_EQ(t, 1.0f);
  // Zero y and z components, outside the y slab: a miss, not a NaN hit.
  EXPECT_FALSE(
      rt::intersectBox(rt::BoxRay(Ray{Point(-1, 1.5f, 0.5f), Vector(1, 0, 0)}),
                       lo, hi, 0.0f, inf, t));
  // -0 direction component behaves as +0.
  EXPECT_TRUE(rt::intersectBox(
      rt::BoxRay(Ray{Point(-1, 0.5f, 0.5f), Vector(1, -0.0f, 0)}), lo, hi, 0.0f,
      inf, t));
  // Origin on the box's face plane, moving inside it (0 * inf = NaN): a hit.
  ASSERT_TRUE(
      rt::intersectBox(rt::BoxRay(Ray{Point(-1, 1.0f, 0.5f), Vector(1, 0, 0)}),
                       lo, hi, 0.0f, inf, t));
  EXPECT_EQ(t, 1.0f);
  ASSERT_TRUE(
      rt::intersectBox(rt::BoxRay(Ray{Point(-1, 0.0f, 0.0f), Vector(1, 0, 0)}),
                       lo, hi, 0.0f, inf, t));
  // Inside: enters at tMin.
  ASSERT_TRUE(
      rt::intersectBox(rt::BoxRay(Ray{Point(0.5f, 0.5f, 0.5f), unit(1, 2, 3)}),
                       lo, hi, 0.25f, inf, t));
  EXPECT_EQ(t, 0.25f);
  // Range ends before the box / box behind the ray.
  EXPECT_FALSE(rt::intersectBox(straight, lo, hi, 0.0f, 0.5f, t));
  EXPECT_FALSE(
      rt::intersectBox(rt::BoxRay(Ray{Point(2, 0.5f, 0.5f), Vector(1, 0, 0)}),
                       lo, hi, 0.0f, inf, t));
  // A flat box (max = min) is still hit head on.
  EXPECT_TRUE(
      rt::intersectBox(rt::BoxRay(Ray{Point(0.5f, -3, 0.5f), Vector(0, 1, 0)}),
                       Point(0, 0, 0), Point(1, 0, 1), 0.0f, inf, t));
}

// Rays grazing the box's edges: whenever the exact slab test (double, on the
// same float ray) finds an overlap, the float test must too.
TEST(Box, NeverMissesWhatTheExactTestHits) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), wide(-50.0f, 50.0f);
  const Point lo(-1.3f, 2.7f, 10.1f), hi(4.9f, 3.3f, 17.5f);
  int exactHits = 0, misses = 0;
  for (int i = 0; i < 100000; ++i) {
    // Aim at a point on a random edge of the box.
    float s = u01(rng);
    int axis = i % 3, corner = (i / 3) % 4;
    float c[3][2] = {{lo.x, hi.x}, {lo.y, hi.y}, {lo.z, hi.z}};
    float target[3];
    target[axis] = c[axis][0] + s * (c[axis][1] - c[axis][0]);
    target[(axis + 1) % 3] = c[(axis + 1) % 3][corner & 1];
    target[(axis + 2) % 3] = c[(axis + 2) % 3][corner >> 1];
    Point origin(wide(rng), wide(rng), wide(rng));
    Vector d =
        unit(target[0] - origin.x, target[1] - origin.y, target[2] - origin.z);
    Ray ray{origin, d};
    // Exact slabs in double (no zero components here).
    double t0 = 0, t1 = 1e30;
    double o[3] = {origin.x, origin.y, origin.z}, dd[3] = {d.x, d.y, d.z};
    for (int k = 0; k < 3; ++k) {
      double a = (c[k][0] - o[k]) / dd[k], b = (c[k][1] - o[k]) / dd[k];
      if (a > b)
        std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t0 > t1)
      continue;
    ++exactHits;
    float t;
    if (!rt::intersectBox(rt::BoxRay(ray), lo, hi, 0.0f, inf, t))
      ++misses;
  }
  EXPECT_GT(exactHits, 10000);
  EXPECT_EQ(misses, 0);
}

// --- triangle ---

TEST(Triangle, KnownHitBarycentricsAndMisses) {
  Point p0(0, 0, 5), p1(2, 0, 5), p2(0, 2, 5);
  Ray ray{Point(0.5f, 0.25f, 0), Vector(0, 0, 1)};
  rt::TriangleHit hit;
  ASSERT_TRUE(
      rt::intersectTriangle(rt::TriangleRay(ray), p0, p1, p2, 0.0f, inf, hit));
  EXPECT_FLOAT_EQ(hit.t, 5.0f);
  EXPECT_FLOAT_EQ(hit.u, 0.25f);  // weight of p1: x / 2
  EXPECT_FLOAT_EQ(hit.v, 0.125f); // weight of p2: y / 2
  // Both windings hit (no back-face culling); the far direction does not.
  EXPECT_TRUE(
      rt::intersectTriangle(rt::TriangleRay(ray), p0, p2, p1, 0.0f, inf, hit));
  EXPECT_FALSE(
      rt::intersectTriangle(rt::TriangleRay(Ray{ray.origin, Vector(0, 0, -1)}),
                            p0, p1, p2, 0.0f, inf, hit));
  EXPECT_FALSE(
      rt::intersectTriangle(rt::TriangleRay(ray), p0, p1, p2, 0.0f, 5.0f, hit));
  EXPECT_FALSE(rt::intersectTriangle(
      rt::TriangleRay(Ray{Point(1.5f, 1.5f, 0), Vector(0, 0, 1)}), p0, p1, p2,
      0.0f, inf, hit));
  // A ray in the triangle's plane (grazing) does not hit it.
  EXPECT_FALSE(rt::intersectTriangle(
      rt::TriangleRay(Ray{Point(-1, 0.5f, 5), Vector(1, 0, 0)}), p0, p1, p2,
      0.0f, inf, hit));
  // Every dominant axis and sign.
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {1.0f, -1.0f}) {
      auto place = [&](float a, float b, float c) {
        float v[3];
        v[axis] = c;
        v[(axis + 1) % 3] = a;
        v[(axis + 2) % 3] = b;
        return Point(v[0], v[1], v[2]);
      };
      Point o = place(0.3f, 0.3f, -sign * 4);
      Point d = place(0.01f, -0.02f, sign);
      rt::TriangleRay r(Ray{o, Vector(d.x, d.y, d.z)});
      ASSERT_TRUE(rt::intersectTriangle(r, place(0, 0, 0), place(1, 0, 0),
                                        place(0, 1, 0), 0.0f, inf, hit))
          << axis << " " << sign;
      EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
    }
}

// Moller-Trumbore in float, the common non-watertight test: the control that
// shows the mesh test below can tell the difference.
bool mollerTrumbore(const Ray &ray, const Point &p0, const Point &p1,
                    const Point &p2) {
  Vector e1 = p1 - p0, e2 = p2 - p0;
  Vector pv = ray.direction.cross(e2);
  float det = e1.dot(pv);
  if (det == 0.0f)
    return false;
  float inv = 1.0f / det;
  Vector tv = ray.origin - p0;
  float u = tv.dot(pv) * inv;
  if (u < 0.0f || u > 1.0f)
    return false;
  Vector qv = tv.cross(e1);
  float v = ray.direction.dot(qv) * inv;
  if (v < 0.0f || u + v > 1.0f)
    return false;
  return e2.dot(qv) * inv > 0.0f;
}

// A jittered grid mesh: rays aimed exactly at its shared edges and vertices
// from random origins hit at least one triangle, always.
TEST(Triangle, WatertightOnSharedEdges) {
  constexpr int n = 8;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> bump(-0.3f, 0.3f), u01(0.0f, 1.0f);
  Point grid[n + 1][n + 1];
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      grid[i][j] =
          Point(100.0f + 1.7f * i, -40.0f + 1.3f * j, 7.0f + bump(rng));
  struct Tri {
    Point a, b, c;
  };
  std::vector<Tri> mesh;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      mesh.push_back({grid[i][j], grid[i + 1][j], grid[i + 1][j + 1]});
      mesh.push_back({grid[i][j], grid[i + 1][j + 1], grid[i][j + 1]});
    }
  int rays = 0, leaks = 0, controlLeaks = 0;
  for (int k = 0; k < 30000; ++k) {
    // An interior edge (horizontal, vertical or diagonal) and a point on it.
    int i = 1 + k % (n - 1), j = 1 + (k / 7) % (n - 1);
    Point a = grid[i][j];
    Point b = k % 3 == 0   ? grid[i + 1][j]
              : k % 3 == 1 ? grid[i][j + 1]
                           : grid[i + 1][j + 1];
    float s = k % 11 == 0 ? 0.0f : u01(rng); // sometimes the vertex itself
    Point target = a + (b - a) * s;
    Point origin(target.x + 30.0f * (u01(rng) - 0.5f),
                 target.y + 30.0f * (u01(rng) - 0.5f),
                 target.z + (k % 2 ? 20.0f : -20.0f) * (0.2f + u01(rng)));
    Ray ray{origin, (target - origin).normalized()};
    rt::TriangleRay r(ray);
    bool any = false, control = false;
    for (const Tri &t : mesh) {
      rt::TriangleHit hit;
      any |= rt::intersectTriangle(r, t.a, t.b, t.c, 0.0f, inf, hit);
      control |= mollerTrumbore(ray, t.a, t.b, t.c);
    }
    ++rays;
    leaks += !any;
    controlLeaks += !control;
  }
  EXPECT_EQ(rays, 30000);
  EXPECT_EQ(leaks, 0);
  EXPECT_GT(controlLeaks, 0) << "the rays do not probe the edges finely enough";
  std::printf("Moller-Trumbore lets %d of %d edge rays through\n", controlLeaks,
              rays);
}

// --- secondary-ray origins ---

TEST(Offset, NearTheOriginUsesAFloatStep) {
  Point p = rt::offsetRayOrigin(Point(0, 0, 0), Vector(0, 1, 0));
  EXPECT_EQ(p.x, 0.0f);
  EXPECT_EQ(p.y, 1.0f / 65536.0f);
  EXPECT_EQ(p.z, 0.0f);
  // Far from the origin, 256 ulps per unit of normal, in the normal's sign.
  Point q =
      rt::offsetRayOrigin(Point(1000.0f, -1000.0f, 1.0f), Vector(0, -1, 0));
  EXPECT_EQ(__builtin_bit_cast(int, q.y),
            __builtin_bit_cast(int, -1000.0f) + 256); // more negative
  EXPECT_LT(q.y, -1000.0f);
  EXPECT_EQ(q.x, 1000.0f);
}

// A wall in the plane x = 0 of a box 560 units wide, two triangles: shadow
// rays from offset points on it never hit either triangle. (With the paper's
// fixed 1/65536 step near zero, rays towards the Cornell box's light re-hit
// the wall's other triangle.)
TEST(Offset, LargeWallThroughTheOriginPlane) {
  Point a(0, 0, 559.2f), b(0, 0, 0), c(0, 548.8f, 0), d(0, 548.8f, 559.2f);
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), s11(-1.0f, 1.0f);
  const Vector n(1, 0, 0);
  int selfHits = 0;
  for (int k = 0; k < 20000; ++k) {
    float u = u01(rng), v = u01(rng) * (1 - u);
    bool first = k % 2 == 0;
    Point p =
        first ? a + (b - a) * u + (c - a) * v : a + (c - a) * u + (d - a) * v;
    Vector dir = unit(0.05f + u01(rng), s11(rng), s11(rng));
    rt::TriangleRay r(Ray{rt::offsetRayOrigin(p, n), dir});
    rt::TriangleHit hit;
    selfHits += rt::intersectTriangle(r, a, b, c, 0.0f, inf, hit) ||
                rt::intersectTriangle(r, a, c, d, 0.0f, inf, hit);
  }
  EXPECT_EQ(selfHits, 0);
}

// Points on triangles with large coordinates, computed from barycentrics: a
// ray leaving from the offset origin into the normal's hemisphere never hits
// its own triangle.
TEST(Offset, SecondaryRaysDoNotReHitTheirSurface) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> big(-20000.0f, 20000.0f),
      small(-30.0f, 30.0f), u01(0.0f, 1.0f), s11(-1.0f, 1.0f);
  int selfHits = 0, trials = 0;
  for (int k = 0; k < 20000; ++k) {
    Point base(big(rng), big(rng), big(rng));
    Point p0 = base + Vector(small(rng), small(rng), small(rng));
    Point p1 = base + Vector(small(rng), small(rng), small(rng));
    Point p2 = base + Vector(small(rng), small(rng), small(rng));
    Vector nRaw = (p1 - p0).cross(p2 - p0);
    if (nRaw.lengthSquared() < 1e-3f)
      continue;
    Vector n = nRaw.normalized();
    float u = u01(rng), v = u01(rng) * (1 - u);
    Point p = p0 + (p1 - p0) * u + (p2 - p0) * v;
    Vector d = unit(s11(rng), s11(rng), s11(rng));
    if (d.dot(n) < 0)
      d = -d;
    if (d.dot(n) < 1e-3f) // parallel to the surface: nothing to test
      continue;
    ++trials;
    Ray ray{rt::offsetRayOrigin(p, n), d};
    rt::TriangleHit hit;
    selfHits +=
        rt::intersectTriangle(rt::TriangleRay(ray), p0, p1, p2, 0.0f, inf, hit);
  }
  EXPECT_GT(trials, 15000);
  EXPECT_EQ(selfHits, 0);
}

} // namespace
