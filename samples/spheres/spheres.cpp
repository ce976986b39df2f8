// The lecture's first ray tracer: a camera, several spheres, one point light,
// diffuse (Lambertian) shading and hard shadows. Geometry uses the runtime's
// affine types: a Point is a place, a Vector a displacement (point - point =
// vector), so mistakes do not compile. Arithmetic is in trax::real (double in a
// --reference build). Spheres are intersected with the formulas
// -DTRAX_RT_VARIANT chooses (robust by default) and shadow rays leave from
// origins -DTRAX_RT_OFFSET chooses (trax/rt/variant.hpp).
#include "trax.hpp"
#include "trax/rt/pixels.hpp"
#include "trax/rt/variant.hpp"

using trax::Color;
using trax::Point;
using trax::Ray;
using trax::real;
using trax::Sphere;
using trax::Vector;

namespace {

constexpr int sphereCount = 5;
constexpr real noHit = 1e30f;

// Built per thread (in its local store); the scene is small enough to live
// there.
struct Scene {
  Sphere spheres[sphereCount] = {
      {Point(0, -1000, 0), 999, Color(0.8f, 0.8f, 0.7f)}, // the ground
      {Point(0, 0, 0), 1, Color(0.9f, 0.2f, 0.2f)},
      {Point(-2.1f, -0.3f, 0.6f), 0.7f, Color(0.2f, 0.8f, 0.3f)},
      {Point(1.9f, -0.4f, 0.9f), 0.6f, Color(0.2f, 0.4f, 0.9f)},
      {Point(0.6f, -0.75f, 1.8f), 0.25f, Color(0.95f, 0.85f, 0.2f)},
  };
  Point light{-4, 6, 5};
  Color lightColor{1, 1, 1};
  Color ambient{0.08f, 0.08f, 0.1f};
  Color sky{0.55f, 0.7f, 0.95f};
};

// The closest sphere other than `skip` the ray hits in (tMin, tMax); -1 if
// none.
int closestHit(const Scene &scene, const Ray &ray, real tMin, real tMax,
               real &tHit, int skip = -1) {
  int hit = -1;
  tHit = tMax;
  for (int i = 0; i < sphereCount; ++i) {
    real t;
    const Sphere &s = scene.spheres[i];
    if (i != skip && trax::rt::selected::intersectSphere(
                         ray, s.center, s.radius, tMin, tHit, t)) {
      tHit = t;
      hit = i;
    }
  }
  return hit;
}

// Secondary rays: with ulp offsets (the default) a shadow ray leaves from the
// offset point and skips the sphere it leaves, which it cannot re-enter (it
// heads to the outside, lambert > 0): for the ground, of radius 999 centred
// 1000 below, no float formula puts a hit point within a few ulps of the
// surface (r^2 alone has ulps of 0.06), so an offset alone would leave acne.
// The textbook way (-DTRAX_RT_OFFSET=epsilon) offsets by a fixed epsilon and
// tests every sphere.
Color shade(const Scene &scene, const Ray &ray) {
  real t;
  int hit = closestHit(scene, ray, 0, noHit, t);
  if (hit < 0)
    return scene.sky * (0.6f + 0.4f * ray.direction.y);
  const Sphere &sphere = scene.spheres[hit];
  Point p = ray.at(t);
  Vector n = sphere.normalAt(p);
  Vector toLight = scene.light - p;
  real distance = toLight.length();
  Vector l = toLight * (real(1) / distance);
  Color color = scene.ambient * sphere.color;
  real lambert = n.dot(l);
  if (lambert > 0) {
    // Shadow ray: is anything between the point and the light?
    real tShadow;
    Ray shadow{trax::rt::selected::offsetRayOrigin(p, n), l};
    int skip = trax::rt::selected::epsilonOffset ? -1 : hit;
    if (closestHit(scene, shadow, 0, distance, tShadow, skip) < 0)
      color += sphere.color * scene.lightColor * lambert;
  }
  return color;
}

} // namespace

void trax_main() {
  trax::Image image;
  Scene scene;
  real aspect =
      static_cast<real>(image.width()) / static_cast<real>(image.height());
  trax::rt::PixelCamera camera(trax::Camera(
      Point(0, 1.2f, 6), Point(0, -0.2f, 0), Vector(0, 1, 0), 40, aspect));
  trax::rt::forEachPixel(image, [&, camera](const trax::rt::Pixel &pixel) {
    image.set(pixel.x, pixel.y, shade(scene, camera.ray(pixel)));
  });
}
