// BVH traversal (trax::rt::Bvh) over scenes loaded by the scene library into
// simtrax's global-memory layout: closest hit and any hit equal brute force
// over every triangle, on random rays.
#include "RtTestSupport.h"
#include "trax/intersect.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace trax::test;

namespace {

// Every triangle, in array order.
rt::SceneHit bruteForce(const LoadedScene &scene, const Ray &ray, float tMin,
                        float tMax) {
  rt::TriangleRay r(ray);
  rt::SceneHit best;
  best.t = tMax;
  for (int i = 0; i < scene.triangleCount(); ++i) {
    int tri = scene.triangles() + rt::triangleWords * i;
    rt::TriangleHit h;
    if (rt::intersectTriangle(r, rt::triangleVertex(tri, 0),
                              rt::triangleVertex(tri, 1),
                              rt::triangleVertex(tri, 2), tMin, best.t, h)) {
      best.triangle = tri;
      best.t = h.t;
    }
  }
  return best;
}

// Random rays from inside and around the scene's bounds [lo, hi].
void checkAgainstBruteForce(const LoadedScene &scene, Point lo, Point hi,
                            int rays, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), s11(-1.0f, 1.0f);
  rt::Bvh bvh(scene.root());
  Vector span = hi - lo;
  int hits = 0;
  for (int k = 0; k < rays; ++k) {
    // Origins from half a span outside to inside the bounds.
    Point o = lo + Vector(span.x * (2 * u01(rng) - 0.5f),
                          span.y * (2 * u01(rng) - 0.5f),
                          span.z * (2 * u01(rng) - 0.5f));
    Vector d(s11(rng), s11(rng), s11(rng));
    if (k % 5 == 0) // some axis-parallel rays: zero direction components
      d = Vector(k % 3 == 0 ? 1.0f : 0.0f, k % 3 == 1 ? -1.0f : 0.0f,
                 k % 3 == 2 ? 1.0f : 0.0f);
    if (d.lengthSquared() < 1e-4f)
      continue;
    Ray ray{o, d.normalized()};
    rt::SceneHit expected = bruteForce(scene, ray, 0.0f, inf);
    rt::SceneHit got = bvh.closestHit(ray, 0.0f, inf);
    ASSERT_EQ(got.found(), expected.found()) << "ray " << k;
    ASSERT_EQ(bvh.anyHit(ray, 0.0f, inf), expected.found()) << "ray " << k;
    if (!expected.found())
      continue;
    ++hits;
    // The same t; the same triangle unless two tie (a shared edge).
    ASSERT_EQ(got.t, expected.t) << "ray " << k;
    if (got.triangle != expected.triangle)
      ASSERT_EQ(bruteForce(scene, ray, 0.0f, inf).t, got.t);
    // Nothing strictly before the closest hit; the shadow-ray range up to
    // just past it finds it.
    ASSERT_FALSE(bvh.anyHit(ray, 0.0f, expected.t)) << "ray " << k;
    ASSERT_TRUE(bvh.anyHit(ray, 0.0f, expected.t * 1.001f)) << "ray " << k;
  }
  EXPECT_GT(hits, rays / 10);
}

TEST(Traversal, CornellBoxEqualsBruteForce) {
  LoadedScene scene(std::filesystem::path(TRAX_SAMPLE_CORNELL_DIR) /
                    "cornell.obj");
  ASSERT_EQ(scene.triangleCount(), 32);
  checkAgainstBruteForce(scene, Point(0, 0, 0), Point(556, 548.8f, 559.2f),
                         4000, 1);
}

// A deeper tree: 3000 random small triangles in a cube.
TEST(Traversal, RandomTriangleSoupEqualsBruteForce) {
  ScratchDirectory dir("trax-rt-test");
  auto model = dir / "soup.obj";
  {
    std::ofstream obj(model);
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> pos(-10.0f, 10.0f), off(-1.0f, 1.0f);
    constexpr int count = 3000;
    for (int i = 0; i < count; ++i) {
      float x = pos(rng), y = pos(rng), z = pos(rng);
      for (int c = 0; c < 3; ++c)
        obj << "v " << x + off(rng) << ' ' << y + off(rng) << ' '
            << z + off(rng) << '\n';
    }
    for (int i = 0; i < count; ++i)
      obj << "f " << 3 * i + 1 << ' ' << 3 * i + 2 << ' ' << 3 * i + 3 << '\n';
  }
  LoadedScene scene(model);
  ASSERT_EQ(scene.triangleCount(), 3000);
  checkAgainstBruteForce(scene, Point(-11, -11, -11), Point(11, 11, 11), 1500,
                         2);
}

} // namespace
