// The textbook formulas (trax/rt/textbook.hpp) give the known answers on easy
// inputs, so that the failures the stress tests count are their numerics, not
// a mistake in writing them down.
#include "trax/rt/textbook.hpp"
#include "RtTestSupport.h"
#include "trax/intersect.hpp"

#include <gtest/gtest.h>

using namespace trax::test;
namespace textbook = trax::rt::textbook;

namespace {

TEST(Textbook, SphereKnownHitsAndMisses) {
  Ray ray{Point(0, 0, -5), Vector(0, 0, 1)};
  float t = 0, tNear = 0, tFar = 0;
  ASSERT_TRUE(
      textbook::intersectSphereRoots(ray, Point(0, 0, 0), 1.0f, tNear, tFar));
  EXPECT_EQ(tNear, 4.0f);
  EXPECT_EQ(tFar, 6.0f);
  ASSERT_TRUE(textbook::intersectSphere(Ray{Point(0, 0, 0), Vector(0, 1, 0)},
                                        Point(0, 0, 0), 2.0f, 0.0f, inf, t));
  EXPECT_EQ(t, 2.0f); // from inside: the exit
  EXPECT_FALSE(
      textbook::intersectSphere(ray, Point(0, 0, 0), 1.0f, 0.0f, 3.9f, t));
  EXPECT_FALSE(
      textbook::intersectSphere(Ray{Point(0, 1.01f, -5), Vector(0, 0, 1)},
                                Point(0, 0, 0), 1.0f, 0.0f, inf, t));
  ASSERT_TRUE(textbook::intersectSphere(Ray{Point(0, 0, -5), Vector(0, 0, 2)},
                                        Point(0, 0, 0), 1.0f, 0.0f, inf, t));
  EXPECT_EQ(t, 2.0f);
}

TEST(Textbook, BoxKnownHitsAndMisses) {
  const Point lo(0, 0, 0), hi(1, 1, 1);
  float t = 0;
  textbook::BoxRay straight(Ray{Point(-1, 0.5f, 0.5f), Vector(1, 0, 0)});
  ASSERT_TRUE(textbook::intersectBox(straight, lo, hi, 0.0f, inf, t));
  EXPECT_EQ(t, 1.0f);
  EXPECT_FALSE(textbook::intersectBox(straight, lo, hi, 0.0f, 0.5f, t));
  EXPECT_FALSE(textbook::intersectBox(
      textbook::BoxRay(Ray{Point(-1, 1.5f, 0.5f), Vector(1, 0, 0)}), lo, hi,
      0.0f, inf, t));
  ASSERT_TRUE(textbook::intersectBox(
      textbook::BoxRay(Ray{Point(0.5f, 0.5f, 0.5f), Vector(0, 0.6f, 0.8f)}), lo,
      hi, 0.25f, inf, t));
  EXPECT_EQ(t, 0.25f); // inside: enters at tMin
}

TEST(Textbook, TriangleKnownHitAndBarycentrics) {
  Point p0(0, 0, 5), p1(2, 0, 5), p2(0, 2, 5);
  Ray ray{Point(0.5f, 0.25f, 0), Vector(0, 0, 1)};
  textbook::TriangleRay r(ray);
  textbook::TriangleHit hit;
  ASSERT_TRUE(textbook::intersectTriangle(r, p0, p1, p2, 0.0f, inf, hit));
  EXPECT_FLOAT_EQ(hit.t, 5.0f);
  EXPECT_FLOAT_EQ(hit.u, 0.25f);  // weight of p1, as trax::rt's
  EXPECT_FLOAT_EQ(hit.v, 0.125f); // weight of p2
  EXPECT_TRUE(textbook::intersectTriangle(r, p0, p2, p1, 0.0f, inf, hit));
  EXPECT_FALSE(textbook::intersectTriangle(r, p0, p1, p2, 0.0f, 5.0f, hit));
  EXPECT_FALSE(textbook::intersectTriangle(
      textbook::TriangleRay(Ray{Point(1.5f, 1.5f, 0), Vector(0, 0, 1)}), p0, p1,
      p2, 0.0f, inf, hit));
  EXPECT_FALSE(textbook::intersectTriangle(
      textbook::TriangleRay(Ray{ray.origin, Vector(0, 0, -1)}), p0, p1, p2,
      0.0f, inf, hit));
}

TEST(Textbook, OffsetIsAFixedEpsilonAlongTheNormal) {
  Point p = textbook::offsetRayOrigin(Point(1, 2, 3), Vector(0, -1, 0));
  EXPECT_EQ(p.x, 1.0f);
  EXPECT_EQ(p.y, 2.0f - textbook::epsilon);
  EXPECT_EQ(p.z, 3.0f);
  // Far from the origin the epsilon is below an ulp: the point does not move.
  Point far = textbook::offsetRayOrigin(Point(1e5f, 0, 0), Vector(1, 0, 0));
  EXPECT_EQ(far.x, 1e5f);
}

} // namespace
