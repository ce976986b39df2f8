// A diffuse path tracer on the Cornell box (run with --model and --view-file
// from samples/cornell and --light-file pathtracer.light): NUM_SAMPLES jittered
// samples per pixel
// (--num-samples), paths of RAY_DEPTH bounces (--ray-depth), cosine-weighted
// bounce directions, and next-event estimation towards the
// point light at every vertex (any-hit shadow rays from ulp-offset origins).
// Surfaces are Lambertian with the MTL's Kd.
//
// Sample s of a pixel uses Hammersley point s % 64 of the scene's table
// (START_HAMMERSLEY: dimensions 0-1 for the pixel jitter, 2-7 for three
// bounces), rotated per pixel and dimension by a hash (Cranley-Patterson), so
// a pixel's samples depend on the pixel only: trax_rand's stream belongs to a
// thread, and which thread takes which pixel differs from run to run and
// between trax-sim and --host. The sample points are float in every build; the
// shading is in trax::real (double in a --reference build), and
// -DTRAX_RT_VARIANT / -DTRAX_RT_OFFSET choose the formulas
// (trax/rt/variant.hpp).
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

// Radiant intensity of the point light (pathtracer.light: 400 mm above the
// floor, Kd / pi * I / r^2 ~ 0.44 there).
constexpr real lightIntensity = 3e5f;
// Near the light 1/r^2 would turn the surface around it (and every path that
// bounces there) into fireflies: closer than 10 cm the falloff stops growing.
constexpr real minLightDistance2 = real(100) * real(100);
constexpr real noHit = 1e30f;

Color diffuseOf(int materials, int id) {
  int a = materials + 25 * id + 4; // Kd (docs/memory-layout.md)
  return {loadf(a, 0), loadf(a, 1), loadf(a, 2)};
}

// An integer hash with good avalanche (Wellons' lowbias32).
unsigned hash(unsigned x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Dimension `dim` of sample `s` of `pixel`, in [0, 1).
class PixelSampler {
public:
  PixelSampler(int pixel, int hammersley)
      : pixel_(static_cast<unsigned>(pixel)), table_(hammersley) {}
  float get(int s, int dim) const {
    unsigned key = hash(pixel_ * 0x9e3779b9u +
                        static_cast<unsigned>(s / 64) * 0x85ebca6bu +
                        static_cast<unsigned>(dim));
    float rotation = static_cast<float>(key >> 8) * 0x1p-24f;
    float base = dim < 8 ? loadf(table_, 8 * (s % 64) + dim) : 0.0f;
    float v = base + rotation;
    return v >= 1.0f ? v - 1.0f : v;
  }

private:
  unsigned pixel_;
  int table_;
};

// Two unit vectors completing n to an orthonormal basis (Duff et al. 2017).
void basis(const Vector &n, Vector &b1, Vector &b2) {
  real sign = trax::copysign(real(1), n.z);
  real a = real(-1) / (sign + n.z);
  real b = n.x * n.y * a;
  b1 = Vector(real(1) + sign * n.x * n.x * a, sign * b, -sign * n.x);
  b2 = Vector(b, sign + n.y * n.y * a, -n.y);
}

// A cosine-distributed direction around n (its pdf cancels Lambert's cosine
// and 1/pi, so the path's throughput is multiplied by Kd alone).
Vector cosineDirection(const Vector &n, real r1, real r2) {
  real phi = real(2) * trax::realPi * r1;
  real r = trax::sqrt(r2);
  Vector b1, b2;
  basis(n, b1, b2);
  return (b1 * (r * trax::cos(phi)) + b2 * (r * trax::sin(phi)) +
          n * trax::sqrt(trax::fmax(real(0), real(1) - r2)))
      .normalized();
}

Color radiance(const trax::rt::selected::Bvh &bvh, const Ray &cameraRay,
               int depth, const Point &light, int materials,
               const PixelSampler &sampler, int sample) {
  Color result, throughput(1, 1, 1);
  Ray ray = cameraRay;
  for (int bounce = 0; bounce < depth; ++bounce) {
    trax::rt::SceneHit hit = bvh.closestHit(ray, 0, noHit);
    if (!hit.found())
      break; // the box is closed but for the camera's side: no sky
    Color kd = diffuseOf(materials, hit.materialId());
    Point p = hit.point();
    Vector n = trax::rt::triangleNormal(hit.triangle);
    if (n.dot(ray.direction) > 0)
      n = -n;
    Point origin = trax::rt::selected::offsetRayOrigin(p, n);
    // Direct light: Kd / pi * I * cos / r^2 when the light is visible.
    Vector toLight = light - origin;
    real distance2 = toLight.lengthSquared();
    real distance = trax::sqrt(distance2);
    Vector l = toLight * (real(1) / distance);
    real cosine = n.dot(l);
    if (cosine > 0 && !bvh.anyHit(Ray{origin, l}, 0, distance))
      result += throughput * kd *
                (lightIntensity * cosine /
                 (trax::realPi * trax::fmax(distance2, minLightDistance2)));
    throughput = throughput * kd;
    ray = Ray{origin, cosineDirection(n, sampler.get(sample, 2 + 2 * bounce),
                                      sampler.get(sample, 3 + 2 * bounce))};
  }
  return result;
}

} // namespace

void trax_main() {
  trax::Image image;
  trax::rt::PixelCamera camera(trax::Camera::fromGlobalMemory(GetCamera()));
  trax::rt::selected::Bvh bvh(GetBVH());
  int samples = loadi(0, TRAX_NUM_SAMPLES), depth = loadi(0, TRAX_RAY_DEPTH);
  int materials = GetMaterials();
  int hammersley = loadi(0, TRAX_START_HAMMERSLEY);
  Point light(loadf(GetLight(), 0), loadf(GetLight(), 1), loadf(GetLight(), 2));
  real invSamples = real(1) / static_cast<real>(samples);
  trax::rt::forEachPixel(image, [&, camera](const trax::rt::Pixel &pixel) {
    Color sum;
    PixelSampler sampler(pixel.index, hammersley);
    for (int s = 0; s < samples; ++s) {
      Ray ray = camera.ray(pixel, sampler.get(s, 0), sampler.get(s, 1));
      sum += radiance(bvh, ray, depth, light, materials, sampler, s);
    }
    Color c = sum * invSamples;
    // Clamp, then gamma 2 for display.
    image.set(pixel.x, pixel.y,
              Color(trax::sqrt(trax::fmin(c.r, real(1))),
                    trax::sqrt(trax::fmin(c.g, real(1))),
                    trax::sqrt(trax::fmin(c.b, real(1)))));
  });
}
