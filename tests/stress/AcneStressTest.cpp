// Self-intersection (shadow acne) at scene scales 1e-3 .. 1e5 and translations
// up to 1e5 from the origin. The scenes are convex closed meshes (a subdivided
// icosphere; a rotated tessellated cube, whose neighbouring triangles are
// coplanar), so a shadow ray that leaves a hit point into the hemisphere of
// the outward normal can meet no triangle at all: every hit it finds is acne.
// Primary rays from outside go through the BVH to a hit; shadow rays leave
// the hit point (SceneHit::point, as the samples do) towards random
// directions, a third of them grazing (cosine 1e-3 .. 0.05), and any hit is
// counted. Robust: rt::Bvh and rt::offsetRayOrigin. Controls: textbook::Bvh
// with the fixed-epsilon origin (p + 1e-4 n) and with t_min = 1e-4.
#include "RtTestSupport.h"
#include "StressScale.h"
#include "StressScene.h"
#include "trax/intersect.hpp"
#include "trax/rt/textbook.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace trax::test;
namespace stress = trax::stress;

namespace {

struct Acne {
  long shadowRays = 0, robust = 0, textbookOffset = 0, textbookTMin = 0;
  void add(const Acne &o) {
    shadowRays += o.shadowRays, robust += o.robust;
    textbookOffset += o.textbookOffset, textbookTMin += o.textbookTMin;
  }
};

// A direction on n's side: uniform on the hemisphere, or grazing.
Vector leaving(const Vector &n, bool grazing, std::mt19937 &rng) {
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (;;) {
    Vector v = unitVector(rng);
    if (grazing) {
      Vector tangent = v - n * v.dot(n);
      if (tangent.lengthSquared() < 1e-6f)
        continue;
      float cosine = 1e-3f + 0.049f * u01(rng);
      v = (tangent.normalized() * std::sqrt(1 - cosine * cosine) + n * cosine)
              .normalized();
    }
    float c = v.dot(n);
    if (c < 0)
      v = -v, c = -c;
    if (c >= 1e-3f)
      return v;
  }
}

// The hit point and the normal on the side the primary ray came from.
template <class Bvh>
bool primaryHit(const Bvh &bvh, const Ray &ray, Point &p, Vector &n) {
  rt::SceneHit hit = bvh.closestHit(ray, 0.0f, inf);
  if (!hit.found())
    return false;
  p = hit.point();
  n = rt::triangleNormal(hit.triangle);
  if (n.dot(ray.direction) > 0)
    n = -n;
  return true;
}

Acne shadowRays(const stress::Mesh &mesh, double scale, const Point &center,
                int primaries, unsigned seed) {
  stress::MeshScene scene(mesh);
  rt::Bvh robust(scene.root());
  rt::textbook::Bvh textbook(scene.root());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> s11(-1.0f, 1.0f);
  Acne acne;
  const float size = static_cast<float>(scale);
  for (int k = 0; k < primaries; ++k) {
    // From 3 sizes away towards a point within half a size of the centre.
    Point eye = center + unitVector(rng) * (3.0f * size);
    Point aim = center + Vector(s11(rng), s11(rng), s11(rng)) * (0.5f * size);
    Ray primary{eye, (aim - eye).normalized()};
    bool grazing = k % 3 == 0;
    Point p;
    Vector n;
    if (primaryHit(robust, primary, p, n)) {
      ++acne.shadowRays;
      Vector l = leaving(n, grazing, rng);
      acne.robust +=
          robust.anyHit(Ray{rt::offsetRayOrigin(p, n), l}, 0.0f, inf);
    }
    if (primaryHit(textbook, primary, p, n)) {
      Vector l = leaving(n, grazing, rng);
      acne.textbookOffset += textbook.anyHit(
          Ray{rt::textbook::offsetRayOrigin(p, n), l}, 0.0f, inf);
      acne.textbookTMin +=
          textbook.anyHit(Ray{p, l}, rt::textbook::epsilon, inf);
    }
  }
  return acne;
}

// Every scale with every translation the float vertices can describe.
void scalesAndTranslations(const char *name, const stress::Mesh &unitMesh,
                           int primaries) {
  const double scales[] = {1e-3, 1e-2, 1e-1, 1, 1e1, 1e2, 1e3, 1e4, 1e5};
  const double translations[] = {0, 1e1, 1e3, 1e5};
  Acne all;
  std::printf("%s: scale translation | shadow rays | acne: robust, textbook "
              "p+eps*n, textbook t_min=eps\n",
              name);
  unsigned seed = 1;
  for (double scale : scales)
    for (double translation : translations) {
      if (!stress::describable(scale, translation))
        continue;
      auto placement =
          stress::placedAlongDiagonal(unitMesh, scale, translation);
      Acne a = shadowRays(placement.mesh, scale, placement.center, primaries,
                          seed++);
      std::printf("%8.0e %8.0e | %6ld | %6ld %6ld %6ld\n", scale, translation,
                  a.shadowRays, a.robust, a.textbookOffset, a.textbookTMin);
      EXPECT_GT(a.shadowRays, primaries / 2);
      EXPECT_EQ(a.robust, 0)
          << "scale " << scale << " translation " << translation;
      all.add(a);
    }
  std::printf("%s: %ld shadow rays; acne: robust %ld, textbook p+eps*n %ld, "
              "textbook t_min=eps %ld\n",
              name, all.shadowRays, all.robust, all.textbookOffset,
              all.textbookTMin);
  EXPECT_EQ(all.robust, 0);
  // The controls: a fixed epsilon fails at some scale.
  EXPECT_GT(all.textbookOffset, 0);
  EXPECT_GT(all.textbookTMin, 0);
}

TEST(AcneStress, IcosphereAtEveryScale) {
  scalesAndTranslations("icosphere", stress::icosphere(4),
                        stress::scaled(6000));
}

TEST(AcneStress, TessellatedCubeAtEveryScale) {
  scalesAndTranslations("cube", stress::tessellatedCube(8),
                        stress::scaled(6000));
}

} // namespace
