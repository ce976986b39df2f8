// Watertightness through the whole traversal: closed meshes with shared
// vertices (a subdivided icosphere, a tessellated cube rotated and
// axis-aligned), loaded with the scene library's BVH, and rays from inside
// each mesh aimed exactly at its shared edges and vertices. A closed surface
// around the origin must stop every such ray; a ray that finds no hit passed
// through a crack. rt::Bvh (watertight triangles, enlarged slabs) must let none
// through; textbook::Bvh (Moller-Trumbore, plain slabs) is the control.
#include "RtTestSupport.h"
#include "StressScale.h"
#include "StressScene.h"
#include "trax/intersect.hpp"
#include "trax/rt/textbook.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace trax::test;
namespace stress = trax::stress;

namespace {

struct Leaks {
  long rays = 0, robust = 0, textbook = 0;
};

// `rays` rays from random points within half the mesh's inradius of its
// centre to points on random edges (one in eight exactly at a vertex).
// `axisRays` of them instead leave along a coordinate axis from a point whose
// other two coordinates are a lattice vertex's (zero direction components,
// through the axis-aligned cube's shared vertices).
Leaks shoot(const stress::Mesh &mesh, const Point &center, float inradius,
            int rays, bool axisRays, unsigned seed) {
  stress::MeshScene scene(mesh);
  EXPECT_EQ(scene.triangleCount(), static_cast<int>(mesh.faces.size()));
  rt::Bvh robust(scene.root());
  rt::textbook::Bvh textbook(scene.root());
  auto vertices = stress::floatVertices(mesh);
  auto point = [&](int v) {
    return Point(vertices[v][0], vertices[v][1], vertices[v][2]);
  };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), s11(-1.0f, 1.0f);
  std::uniform_int_distribution<int> face(0, int(mesh.faces.size()) - 1);
  Leaks leaks;
  for (int k = 0; k < rays; ++k) {
    Ray ray;
    if (axisRays && k % 4 == 0) {
      // Through a vertex: origin shares two coordinates with it.
      Point v = point(mesh.faces[face(rng)][k / 4 % 3]);
      int axis = k / 12 % 3;
      float o[3] = {v.x, v.y, v.z}, d[3] = {0, 0, 0};
      o[axis] = (&center.x)[axis];
      d[axis] = (&v.x)[axis] > o[axis] ? 1.0f : -1.0f;
      ray = Ray{Point(o[0], o[1], o[2]), Vector(d[0], d[1], d[2])};
    } else {
      Point origin = center + Vector(s11(rng), s11(rng), s11(rng)) *
                                  (0.5f * inradius / 1.7320508f);
      const auto &f = mesh.faces[face(rng)];
      int e = k % 3;
      Point a = point(f[e]), b = point(f[(e + 1) % 3]);
      float s = k % 8 == 0 ? 0.0f : u01(rng);
      Point target = a + (b - a) * s;
      ray = Ray{origin, (target - origin).normalized()};
    }
    ++leaks.rays;
    leaks.robust += !robust.closestHit(ray, 0.0f, inf).found();
    leaks.textbook += !textbook.closestHit(ray, 0.0f, inf).found();
  }
  return leaks;
}

void report(const char *name, const Leaks &l) {
  std::printf("%s: %ld rays at shared edges and vertices; robust lets %ld "
              "through, textbook %ld (%.3f%%)\n",
              name, l.rays, l.robust, l.textbook, 100.0 * l.textbook / l.rays);
}

TEST(WatertightStress, SubdividedIcosphere) {
  // 20480 triangles, radius 10 around (100, -50, 30); the inradius of the
  // polyhedron is within 0.1% of the radius.
  auto mesh = stress::placed(stress::icosphere(5), 10.0, {100, -50, 30}, true);
  Leaks l =
      shoot(mesh, Point(100, -50, 30), 9.9f, stress::scaled(400000), false, 21);
  report("icosphere", l);
  EXPECT_EQ(l.robust, 0);
  EXPECT_GT(l.textbook, 0) << "the rays do not probe the edges finely enough";
}

TEST(WatertightStress, RotatedTessellatedCube) {
  auto mesh =
      stress::placed(stress::tessellatedCube(32), 10.0, {-20, 40, 7}, true);
  Leaks l =
      shoot(mesh, Point(-20, 40, 7), 10.0f, stress::scaled(300000), false, 22);
  report("rotated cube", l);
  EXPECT_EQ(l.robust, 0);
  EXPECT_GT(l.textbook, 0);
}

TEST(WatertightStress, AxisAlignedTessellatedCube) {
  // Faces on the BVH boxes' planes; a quarter of the rays along the axes.
  auto mesh =
      stress::placed(stress::tessellatedCube(32), 10.0, {-20, 40, 7}, false);
  Leaks l =
      shoot(mesh, Point(-20, 40, 7), 10.0f, stress::scaled(300000), true, 23);
  report("axis-aligned cube", l);
  EXPECT_EQ(l.robust, 0);
  EXPECT_GT(l.textbook, 0);
}

// The icosphere at every scale and translation of the acne test: the
// watertight edge tests do not depend on the scene's scale.
TEST(WatertightStress, IcosphereAtEveryScale) {
  Leaks all;
  std::printf("scale translation | rays | leaks: robust textbook\n");
  unsigned seed = 100;
  for (double scale : {1e-3, 1e-1, 1e1, 1e3, 1e5})
    for (double translation : {0.0, 1e1, 1e3, 1e5}) {
      if (!stress::describable(scale, translation))
        continue;
      auto placement =
          stress::placedAlongDiagonal(stress::icosphere(4), scale, translation);
      Leaks l = shoot(placement.mesh, placement.center, float(0.99 * scale),
                      stress::scaled(25000), false, seed++);
      std::printf("%8.0e %8.0e | %6ld | %6ld %6ld\n", scale, translation,
                  l.rays, l.robust, l.textbook);
      EXPECT_EQ(l.robust, 0)
          << "scale " << scale << " translation " << translation;
      all.rays += l.rays, all.robust += l.robust, all.textbook += l.textbook;
    }
  report("icosphere at every scale", all);
  EXPECT_EQ(all.robust, 0);
  EXPECT_GT(all.textbook, 0);
}

} // namespace
