// The lecture's spheres scene with many spheres: a 10 x 10 grid of small
// spheres of varying size and colour on a ground plane, one point light,
// Lambert shading and hard shadows. Each grid row sits in an axis-aligned box,
// so a ray tests a row's spheres only when it meets the row's box (the slab
// test of trax/rt/box.hpp); spheres use the precise intersection of
// trax/rt/sphere.hpp (the ground's radius of 1000 next to radii of 0.2 is
// where the textbook formula loses digits) and shadow rays leave from
// ulp-offset origins (trax/rt/offset.hpp). Arithmetic is in trax::real (double
// in a --reference build); -DTRAX_RT_VARIANT and -DTRAX_RT_OFFSET choose the
// formulas (trax/rt/variant.hpp).
#include "trax.hpp"
#include "trax/intersect.hpp"
#include "trax/rt/pixels.hpp"
#include "trax/rt/variant.hpp"

using trax::Color;
using trax::Point;
using trax::Ray;
using trax::real;
using trax::Vector;

namespace {

constexpr int gridSize = 10;
constexpr real spacing = 0.6f;
constexpr real maxRadius = 0.25f;
constexpr real noHit = 1e30f;

// Sphere (row, column), computed instead of stored: every thread would
// otherwise copy 100 spheres into its small local store.
real radiusOf(int row, int column) {
  return 0.12f + 0.013f * static_cast<real>((row * 7 + column * 3) % 10);
}
Point centerOf(int row, int column) {
  real x = (static_cast<real>(column) - 0.5f * (gridSize - 1)) * spacing;
  real z = (static_cast<real>(row) - 0.5f * (gridSize - 1)) * spacing;
  return {x, radiusOf(row, column), z};
}
Color colorOf(int row, int column) {
  real r = static_cast<real>((row * 5 + column * 2) % 7) / real(6);
  real g = static_cast<real>((row * 3 + column * 5) % 5) / real(4);
  real b = static_cast<real>((row + column * 4) % 6) / real(5);
  return {0.15f + 0.8f * r, 0.15f + 0.8f * g, 0.15f + 0.8f * b};
}

// The closest sphere in (tMin, tMax): index row * gridSize + column, -2 for
// the ground, -1 for none.
int closestHit(const Ray &ray, real tMin, real tMax, real &tHit) {
  int hit = -1;
  tHit = tMax;
  real t = -ray.origin.y / ray.direction.y; // the ground, y = 0
  if (t > tMin && t < tHit) {
    tHit = t;
    hit = -2;
  }
  trax::rt::selected::BoxRay boxRay(ray);
  real half = 0.5f * gridSize * spacing;
  for (int row = 0; row < gridSize; ++row) {
    real z = (static_cast<real>(row) - 0.5f * (gridSize - 1)) * spacing;
    real tEnter;
    if (!trax::rt::selected::intersectBox(
            boxRay, Point(-half, 0, z - maxRadius),
            Point(half, real(2) * maxRadius, z + maxRadius), tMin, tHit,
            tEnter))
      continue;
    for (int column = 0; column < gridSize; ++column)
      if (trax::rt::selected::intersectSphere(ray, centerOf(row, column),
                                              radiusOf(row, column), tMin, tHit,
                                              t)) {
        tHit = t;
        hit = row * gridSize + column;
      }
  }
  return hit;
}

Color shade(const Ray &ray, const Point &light) {
  real t;
  int hit = closestHit(ray, 0, noHit, t);
  if (hit == -1)
    return Color(0.55f, 0.7f, 0.95f) * (0.6f + 0.4f * ray.direction.y);
  int row = hit / gridSize, column = hit % gridSize;
  Color albedo = hit == -2 ? Color(0.8f, 0.8f, 0.7f) : colorOf(row, column);
  Point p = ray.at(t);
  Vector n(0, 1, 0);
  if (hit == -2)
    p.y = 0; // exactly on the plane, as the offset assumes
  else
    n = (p - centerOf(row, column)).normalized();
  Color color = albedo * 0.08f;
  Vector toLight = light - p;
  real distance = toLight.length();
  Vector l = toLight * (real(1) / distance);
  real lambert = n.dot(l);
  if (lambert > 0) {
    Point origin = trax::rt::selected::offsetRayOrigin(p, n);
    real tShadow;
    if (closestHit(Ray{origin, l}, 0, distance, tShadow) == -1)
      color += albedo * lambert;
  }
  return color;
}

} // namespace

void trax_main() {
  trax::Image image;
  real aspect =
      static_cast<real>(image.width()) / static_cast<real>(image.height());
  trax::rt::PixelCamera camera(trax::Camera(
      Point(0, 2.6f, 5.2f), Point(0, 0, 0), Vector(0, 1, 0), 45, aspect));
  Point light(-4, 7, 4);
  trax::rt::forEachPixel(image, [&, camera](const trax::rt::Pixel &pixel) {
    image.set(pixel.x, pixel.y, shade(camera.ray(pixel), light));
  });
}
