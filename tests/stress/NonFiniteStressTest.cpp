// Degenerate triangles, zero direction components, NaN and infinity inputs to
// the routines themselves: whenever a robust trax::rt routine reports a hit,
// its t (and u, v) are finite, for random inputs drawn from the IEEE edge
// classes (+-0, denormals, +-inf, NaN, huge and tiny values) and degenerate
// triangles (a repeated vertex, collinear vertices). The shading path with
// such inputs is checked on the cornell sample itself (CornellNonFinite.cpp).
#include "RtTestSupport.h"
#include "StressScale.h"
#include "trax/intersect.hpp"
#include "trax/rt/textbook.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

using namespace trax::test;

namespace {

constexpr float nan = std::numeric_limits<float>::quiet_NaN();

// A float from the IEEE edge classes, or an ordinary value.
float edgeValue(std::mt19937 &rng) {
  static const float classes[] = {0.0f,    -0.0f,  1.0f,  -1.0f, 1e-45f,
                                  -1e-40f, 1e-30f, 1e30f, 3e38f, -3e38f,
                                  inf,     -inf,   nan,   0.5f,  2.0f};
  std::uniform_int_distribution<int> pick(0, 2 * std::size(classes) - 1);
  std::uniform_real_distribution<float> ordinary(-10.0f, 10.0f);
  int k = pick(rng);
  return k < int(std::size(classes)) ? classes[k] : ordinary(rng);
}

Point edgePoint(std::mt19937 &rng) {
  return {edgeValue(rng), edgeValue(rng), edgeValue(rng)};
}
Vector edgeVector(std::mt19937 &rng) {
  return {edgeValue(rng), edgeValue(rng), edgeValue(rng)};
}

struct Tally {
  long calls = 0, hits = 0, nonFiniteHits = 0;
};

void tally(Tally &t, bool hit, std::initializer_list<float> outputs) {
  ++t.calls;
  if (!hit)
    return;
  ++t.hits;
  for (float v : outputs)
    if (!std::isfinite(v)) {
      ++t.nonFiniteHits;
      return;
    }
}

TEST(NonFiniteStress, RoutinesReportOnlyFiniteHits) {
  std::mt19937 rng(31);
  const int calls = trax::stress::scaled(300000);
  Tally sphere, box, triangle, tbSphere, tbTriangle;
  for (int k = 0; k < calls; ++k) {
    Ray ray{edgePoint(rng), edgeVector(rng)};
    Point c = edgePoint(rng), p1 = edgePoint(rng), p2 = edgePoint(rng);
    float radius = edgeValue(rng), t = 0;
    // Degenerate triangles: a repeated vertex, collinear vertices.
    if (k % 7 == 0)
      p2 = p1;
    if (k % 7 == 1)
      p2 = c + (p1 - c) * 2.0f;
    tally(sphere, rt::intersectSphere(ray, c, radius, 0.0f, inf, t), {t});
    tally(tbSphere, rt::textbook::intersectSphere(ray, c, radius, 0.0f, inf, t),
          {t});
    float tEnter = 0;
    tally(box, rt::intersectBox(rt::BoxRay(ray), c, p1, 0.0f, 1e30f, tEnter),
          {tEnter});
    rt::TriangleHit h;
    tally(triangle,
          rt::intersectTriangle(rt::TriangleRay(ray), c, p1, p2, 0.0f, inf, h),
          {h.t, h.u, h.v});
    tally(tbTriangle,
          rt::textbook::intersectTriangle(rt::textbook::TriangleRay(ray), c, p1,
                                          p2, 0.0f, inf, h),
          {h.t, h.u, h.v});
  }
  auto print = [](const char *name, const Tally &t) {
    std::printf("%-18s %ld calls, %ld hits, %ld with a non-finite t/u/v\n",
                name, t.calls, t.hits, t.nonFiniteHits);
  };
  print("sphere", sphere);
  print("box", box);
  print("triangle", triangle);
  print("textbook sphere", tbSphere);
  print("textbook triangle", tbTriangle);
  EXPECT_GT(sphere.hits, calls / 100);
  EXPECT_GT(triangle.hits, calls / 1000);
  EXPECT_EQ(sphere.nonFiniteHits, 0);
  EXPECT_EQ(box.nonFiniteHits, 0);
  EXPECT_EQ(triangle.nonFiniteHits, 0);
}

} // namespace
