// The lecture's first ray tracer: a camera, several spheres, one point light, diffuse
// (Lambertian) shading and hard shadows. Geometry uses the runtime's affine types: a Point
// is a place, a Vector a displacement (point - point = vector), so mistakes do not compile.
#include "trax.hpp"

using trax::Color;
using trax::Point;
using trax::Ray;
using trax::Sphere;
using trax::Vector;

namespace {

constexpr int sphereCount = 5;
constexpr float noHit = 1e30f;

// Built per thread (in its local store); the scene is small enough to live there.
struct Scene {
  Sphere spheres[sphereCount] = {
      {Point(0.0f, -1000.0f, 0.0f), 999.0f, Color(0.8f, 0.8f, 0.7f)}, // the ground
      {Point(0.0f, 0.0f, 0.0f), 1.0f, Color(0.9f, 0.2f, 0.2f)},
      {Point(-2.1f, -0.3f, 0.6f), 0.7f, Color(0.2f, 0.8f, 0.3f)},
      {Point(1.9f, -0.4f, 0.9f), 0.6f, Color(0.2f, 0.4f, 0.9f)},
      {Point(0.6f, -0.75f, 1.8f), 0.25f, Color(0.95f, 0.85f, 0.2f)},
  };
  Point light{-4.0f, 6.0f, 5.0f};
  Color lightColor{1.0f, 1.0f, 1.0f};
  Color ambient{0.08f, 0.08f, 0.1f};
  Color sky{0.55f, 0.7f, 0.95f};
};

// The closest sphere the ray hits in (tMin, tMax); -1 if none.
int closestHit(const Scene &scene, const Ray &ray, float tMin, float tMax, float &tHit) {
  int hit = -1;
  tHit = tMax;
  for (int i = 0; i < sphereCount; ++i) {
    float t;
    if (scene.spheres[i].intersect(ray, tMin, tHit, t)) {
      tHit = t;
      hit = i;
    }
  }
  return hit;
}

Color shade(const Scene &scene, const Ray &ray) {
  float t;
  int hit = closestHit(scene, ray, 1e-3f, noHit, t);
  if (hit < 0)
    return scene.sky * (0.6f + 0.4f * ray.direction.y);
  const Sphere &sphere = scene.spheres[hit];
  Point p = ray.at(t);
  Vector n = sphere.normalAt(p);
  Vector toLight = scene.light - p;
  float distance = toLight.length();
  Vector l = toLight * (1.0f / distance);
  Color color = scene.ambient * sphere.color;
  float lambert = n.dot(l);
  if (lambert > 0.0f) {
    // Shadow ray: is anything between the point and the light?
    float tShadow;
    Ray shadow{p + n * 1e-3f, l};
    if (closestHit(scene, shadow, 1e-3f, distance, tShadow) < 0)
      color += sphere.color * scene.lightColor * lambert;
  }
  return color;
}

} // namespace

void trax_main() {
  trax::Image image;
  Scene scene;
  float aspect = static_cast<float>(image.width()) / static_cast<float>(image.height());
  trax::Camera camera(Point(0.0f, 1.2f, 6.0f), Point(0.0f, -0.2f, 0.0f), Vector(0.0f, 1.0f, 0.0f),
                      40.0f, aspect);
  float invWidth = GetInvXRes(), invHeight = GetInvYRes();
  for (int pixel = atomicinc(0); pixel < image.pixels(); pixel = atomicinc(0)) {
    int x = pixel % image.width(), y = pixel / image.width();
    Ray ray = camera.ray((x + 0.5f) * invWidth, (y + 0.5f) * invHeight);
    image.set(x, y, shade(scene, ray));
  }
}
