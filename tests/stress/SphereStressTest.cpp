// Ray/sphere at radii 1e-4 .. 1e5 and distances up to 1e6, with grazing rays:
// hit/miss and t of trax::rt::intersectSphere against an exact reference
// computed in long double from the same float inputs, and the same count for
// the textbook quadratic (its failures expected, counted and printed).
//
// Tolerances (why): the inputs are floats, so no binary32 computation can
// resolve the impact parameter p (the distance from the centre to the ray's
// line) better than a few ulps of the origin's distance D = |O - C|. A ray
// counts as decidable when |p - r| exceeds hitBand = 16 ulp(max(D, r)); on
// those, hit/miss must agree. For hits, t = b' -+ h (h = sqrt(r^2 - p^2), the
// half chord) moves by p/h times the error in p, so t must be within
// tBand = 16 ulp(max(D, r)) * (1 + p/h) of the exact t.
#include "RtTestSupport.h"
#include "StressScale.h"
#include "trax/intersect.hpp"
#include "trax/rt/textbook.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

using namespace trax::test;

namespace {

constexpr double bandUlps = 16;

double ulpOf(double x) {
  float f = static_cast<float>(std::fabs(x));
  return std::nextafter(f, inf) - f;
}

// The exact geometry of one float ray and sphere (long double: 64-bit
// mantissas, far below the float errors measured).
struct Exact {
  long double p = 0, h = 0, tNear = 0, tFar = 0, distance = 0;
  bool hits = false;
};

Exact exact(const Ray &ray, const Point &center, float radius) {
  using LD = long double;
  LD f[3] = {LD(ray.origin.x) - center.x, LD(ray.origin.y) - center.y,
             LD(ray.origin.z) - center.z};
  LD d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  LD a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  LD fd = f[0] * d[0] + f[1] * d[1] + f[2] * d[2];
  LD s = fd / a, p2 = 0, f2 = 0;
  for (int k = 0; k < 3; ++k) {
    LD c = f[k] - s * d[k];
    p2 += c * c;
    f2 += f[k] * f[k];
  }
  Exact e;
  e.distance = std::sqrt(f2);
  e.p = std::sqrt(p2);
  LD r = radius, disc = r * r - p2;
  e.hits = disc >= 0;
  if (e.hits) {
    e.h = std::sqrt(disc); // half chord in units of |d|
    LD sa = std::sqrt(a);
    e.tNear = (-s * sa - e.h) / sa;
    e.tFar = (-s * sa + e.h) / sa;
  }
  return e;
}

struct Tally {
  long rays = 0, decidable = 0, wrongHitMiss = 0, hitsChecked = 0, wrongT = 0;
  double worstT = 0; // worst |t - exact| / tBand on hits
  void add(const Tally &o) {
    rays += o.rays, decidable += o.decidable, wrongHitMiss += o.wrongHitMiss;
    hitsChecked += o.hitsChecked, wrongT += o.wrongT;
    worstT = std::max(worstT, o.worstT);
  }
};

template <class Intersect>
void check(Intersect intersect, const Ray &ray, const Point &center,
           float radius, const Exact &e, Tally &tally) {
  ++tally.rays;
  double scale = ulpOf(std::max<double>(e.distance, radius));
  double hitBand = bandUlps * scale;
  float t = 0;
  bool hit = intersect(ray, center, radius, 0.0f, inf, t);
  // The exact nearest t > 0 (both roots negative: no hit in (0, inf)).
  long double tExact = e.tNear > 0 ? e.tNear : e.tFar;
  bool ahead = e.hits && e.tFar > 0;
  if (std::fabs(double(e.p - radius)) <= hitBand)
    return; // within the band no float test can decide
  ++tally.decidable;
  if (hit != ahead) {
    ++tally.wrongHitMiss;
    return;
  }
  if (!hit)
    return;
  ++tally.hitsChecked;
  double tBand = hitBand * (1.0 + double(e.p / std::max(e.h, 1e-300L)));
  double err = std::fabs(double(t - tExact)) / tBand;
  tally.worstT = std::max(tally.worstT, err);
  if (err > 1.0 || !std::isfinite(t))
    ++tally.wrongT;
}

bool robust(const Ray &ray, const Point &c, float r, float tMin, float tMax,
            float &t) {
  return rt::intersectSphere(ray, c, r, tMin, tMax, t);
}
bool textbook(const Ray &ray, const Point &c, float r, float tMin, float tMax,
              float &t) {
  return rt::textbook::intersectSphere(ray, c, r, tMin, tMax, t);
}

TEST(SphereStress, RadiiAndDistancesAgainstExact) {
  const float radii[] = {1e-4f, 1e-3f, 1e-2f, 1e-1f, 1.0f,
                         1e1f,  1e2f,  1e3f,  1e4f,  1e5f};
  const float distances[] = {1e-3f, 1e-1f, 1e1f, 1e3f, 1e5f, 1e6f};
  const int raysPerCase = trax::stress::scaled(20000);
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  Tally robustAll, textbookAll;
  std::map<int, std::pair<Tally, Tally>> byRatio; // log10(distance / radius)
  std::printf("%9s %9s | robust: decidable wrong-hit/miss wrong-t | textbook: "
              "decidable wrong-hit/miss wrong-t\n",
              "radius", "distance");
  for (float radius : radii) {
    // Origins inside (0.5 r), just outside (2 r), and at the fixed distances
    // beyond the sphere.
    std::vector<float> cases = {0.5f * radius, 2.0f * radius};
    for (float d : distances)
      if (d > 2 * radius)
        cases.push_back(d);
    for (float distance : cases) {
      Tally r, tb;
      for (int k = 0; k < raysPerCase; ++k) {
        Point center(radius * (u01(rng) - 0.5f), radius * (u01(rng) - 0.5f),
                     radius * (u01(rng) - 0.5f));
        Vector out = unitVector(rng);
        Point origin = center + out * distance;
        // Aim at impact parameter s r: a third uniform in the disc, a third
        // grazing (|s - 1| from 1e-1 down to 1e-7), a third near misses.
        float s;
        if (k % 3 == 0)
          s = u01(rng);
        else if (k % 3 == 1)
          s = 1.0f + (u01(rng) < 0.5f ? -1.0f : 1.0f) *
                         std::pow(10.0f, -1.0f - 6.0f * u01(rng));
        else
          s = 1.0f + 0.5f * u01(rng);
        Vector side = unitVector(rng).cross(out);
        if (side.lengthSquared() < 1e-6f)
          continue;
        Point target = center + side.normalized() * (s * radius);
        Vector d = target - origin;
        if (!(d.lengthSquared() > 0))
          continue;
        Ray ray{origin, d.normalized()};
        Exact e = exact(ray, center, radius);
        check(robust, ray, center, radius, e, r);
        check(textbook, ray, center, radius, e, tb);
      }
      std::printf("%9.0e %9.0e | %6ld %6ld %6ld | %6ld %6ld %6ld\n", radius,
                  distance, r.decidable, r.wrongHitMiss, r.wrongT, tb.decidable,
                  tb.wrongHitMiss, tb.wrongT);
      robustAll.add(r);
      textbookAll.add(tb);
      auto &group =
          byRatio[static_cast<int>(std::lround(std::log10(distance / radius)))];
      group.first.add(r);
      group.second.add(tb);
    }
  }
  std::printf("distance/radius | rays decidable | robust wrong hit/miss, "
              "wrong t | textbook wrong hit/miss, wrong t of hits\n");
  for (const auto &[ratio, group] : byRatio)
    std::printf("1e%-3d | %7ld %7ld | %5ld %5ld | %6ld %6ld of %6ld\n", ratio,
                group.first.rays, group.first.decidable,
                group.first.wrongHitMiss, group.first.wrongT,
                group.second.wrongHitMiss, group.second.wrongT,
                group.second.hitsChecked);
  std::printf("all: %ld rays; robust: %ld decidable, %ld wrong hit/miss, %ld "
              "hits, %ld wrong t (worst %.3f of the band); textbook: %ld wrong "
              "hit/miss, %ld wrong t of %ld hits\n",
              robustAll.rays, robustAll.decidable, robustAll.wrongHitMiss,
              robustAll.hitsChecked, robustAll.wrongT, robustAll.worstT,
              textbookAll.wrongHitMiss, textbookAll.wrongT,
              textbookAll.hitsChecked);
  EXPECT_GT(robustAll.decidable, robustAll.rays / 2);
  EXPECT_EQ(robustAll.wrongHitMiss, 0);
  EXPECT_EQ(robustAll.wrongT, 0);
  // The control: the textbook quadratic fails on these rays.
  EXPECT_GT(textbookAll.wrongHitMiss + textbookAll.wrongT, 0);
}

} // namespace
