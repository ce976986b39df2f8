// The lecture's spheres scene with many spheres: a 10 x 10 grid of small
// spheres of varying size and colour on a ground plane, one point light,
// Lambert shading and hard shadows. Each grid row sits in an axis-aligned box,
// so a ray tests a row's spheres only when it meets the row's box (the slab
// test of trax/rt/box.hpp); spheres use the precise intersection of
// trax/rt/sphere.hpp (the ground's radius of 1000 next to radii of 0.2 is
// where the textbook formula loses digits) and shadow rays leave from
// ulp-offset origins (trax/rt/offset.hpp).
#include "trax.hpp"
#include "trax/intersect.hpp"

using trax::Color;
using trax::Point;
using trax::Ray;
using trax::Vector;

namespace {

constexpr int gridSize = 10;
constexpr float spacing = 0.6f;
constexpr float maxRadius = 0.25f;
constexpr float noHit = 1e30f;

// Sphere (row, column), computed instead of stored: every thread would
// otherwise copy 100 spheres into its small local store.
float radiusOf(int row, int column) {
  return 0.12f + 0.013f * static_cast<float>((row * 7 + column * 3) % 10);
}
Point centerOf(int row, int column) {
  float x = (static_cast<float>(column) - 0.5f * (gridSize - 1)) * spacing;
  float z = (static_cast<float>(row) - 0.5f * (gridSize - 1)) * spacing;
  return {x, radiusOf(row, column), z};
}
Color colorOf(int row, int column) {
  float r = static_cast<float>((row * 5 + column * 2) % 7) / 6.0f;
  float g = static_cast<float>((row * 3 + column * 5) % 5) / 4.0f;
  float b = static_cast<float>((row + column * 4) % 6) / 5.0f;
  return {0.15f + 0.8f * r, 0.15f + 0.8f * g, 0.15f + 0.8f * b};
}

// The closest sphere in (tMin, tMax): index row * gridSize + column, -2 for
// the ground, -1 for none.
int closestHit(const Ray &ray, float tMin, float tMax, float &tHit) {
  int hit = -1;
  tHit = tMax;
  float t = -ray.origin.y / ray.direction.y; // the ground, y = 0
  if (t > tMin && t < tHit) {
    tHit = t;
    hit = -2;
  }
  trax::rt::BoxRay boxRay(ray);
  float half = 0.5f * gridSize * spacing;
  for (int row = 0; row < gridSize; ++row) {
    float z = (static_cast<float>(row) - 0.5f * (gridSize - 1)) * spacing;
    float tEnter;
    if (!trax::rt::intersectBox(boxRay, Point(-half, 0.0f, z - maxRadius),
                                Point(half, 2.0f * maxRadius, z + maxRadius),
                                tMin, tHit, tEnter))
      continue;
    for (int column = 0; column < gridSize; ++column)
      if (trax::rt::intersectSphere(ray, centerOf(row, column),
                                    radiusOf(row, column), tMin, tHit, t)) {
        tHit = t;
        hit = row * gridSize + column;
      }
  }
  return hit;
}

Color shade(const Ray &ray, const Point &light) {
  float t;
  int hit = closestHit(ray, 0.0f, noHit, t);
  if (hit == -1)
    return Color(0.55f, 0.7f, 0.95f) * (0.6f + 0.4f * ray.direction.y);
  int row = hit / gridSize, column = hit % gridSize;
  Color albedo = hit == -2 ? Color(0.8f, 0.8f, 0.7f) : colorOf(row, column);
  Point p = ray.at(t);
  Vector n(0.0f, 1.0f, 0.0f);
  if (hit == -2)
    p.y = 0.0f; // exactly on the plane, as the offset assumes
  else
    n = (p - centerOf(row, column)).normalized();
  Color color = albedo * 0.08f;
  Vector toLight = light - p;
  float distance = toLight.length();
  Vector l = toLight * (1.0f / distance);
  float lambert = n.dot(l);
  if (lambert > 0.0f) {
    Point origin = trax::rt::offsetRayOrigin(p, n);
    float tShadow;
    if (closestHit(Ray{origin, l}, 0.0f, distance, tShadow) == -1)
      color += albedo * lambert;
  }
  return color;
}

} // namespace

void trax_main() {
  trax::Image image;
  float aspect =
      static_cast<float>(image.width()) / static_cast<float>(image.height());
  trax::Camera camera(Point(0.0f, 2.6f, 5.2f), Point(0.0f, 0.0f, 0.0f),
                      Vector(0.0f, 1.0f, 0.0f), 45.0f, aspect);
  Point light(-4.0f, 7.0f, 4.0f);
  float invWidth = GetInvXRes(), invHeight = GetInvYRes();
  for (int pixel = atomicinc(0); pixel < image.pixels(); pixel = atomicinc(0)) {
    int x = pixel % image.width(), y = pixel / image.width();
    Ray ray = camera.ray((x + 0.5f) * invWidth, (y + 0.5f) * invHeight);
    image.set(x, y, shade(ray, light));
  }
}
