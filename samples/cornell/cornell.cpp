// The Cornell box ray cast from the scene in global memory (run with
// --model cornell.obj --view-file cornell.view --light-file cornell.light):
// primary rays from the .view camera through the BVH, a point light with hard
// shadows (any-hit shadow rays from ulp-offset origins), and Lambert plus Phong
// shading from each triangle's MTL material (Ka, Kd, Ks). Arithmetic is in
// trax::real (double in a --reference build); -DTRAX_RT_VARIANT and
// -DTRAX_RT_OFFSET choose the intersection and offset formulas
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

constexpr real ambientLight = 0.1f;
constexpr real phongExponent = 32; // the layout carries no Ns
constexpr real noHit = 1e30f;

struct Material {
  Color ambient, diffuse, specular;
};

// Words 1-9 of a 25-word material: Ka, Kd, Ks (docs/memory-layout.md).
Material loadMaterial(int materials, int id) {
  int a = materials + 25 * id;
  return {Color(loadf(a, 1), loadf(a, 2), loadf(a, 3)),
          Color(loadf(a, 4), loadf(a, 5), loadf(a, 6)),
          Color(loadf(a, 7), loadf(a, 8), loadf(a, 9))};
}

Color loadColor(int address) {
  return {loadf(address, 0), loadf(address, 1), loadf(address, 2)};
}

Color shade(const trax::rt::selected::Bvh &bvh, const Ray &ray) {
  trax::rt::SceneHit hit = bvh.closestHit(ray, 0, noHit);
  if (!hit.found())
    return loadColor(GetBackground());
  Material m = loadMaterial(GetMaterials(), hit.materialId());
  Point p = hit.point();
  Vector n = trax::rt::triangleNormal(hit.triangle);
  if (n.dot(ray.direction) > 0) // the side the ray sees
    n = -n;
  Color color = m.ambient * ambientLight;
  Point light(loadf(GetLight(), 0), loadf(GetLight(), 1), loadf(GetLight(), 2));
  Vector toLight = light - p;
  real distance = toLight.length();
  Vector l = toLight * (real(1) / distance);
  real lambert = n.dot(l);
  if (!(lambert > 0)) // also NaN: a light exactly at p (tests/stress/nonfinite)
    return color;
  Point origin = trax::rt::selected::offsetRayOrigin(p, n);
  if (bvh.anyHit(Ray{origin, l}, 0, (light - origin).length()))
    return color; // in shadow
  color += m.diffuse * lambert;
  Vector reflected = n * (real(2) * lambert) - l;
  real highlight = -reflected.dot(ray.direction);
  if (highlight > 0)
    color += m.specular * trax::pow(highlight, phongExponent);
  return color;
}

} // namespace

void trax_main() {
  trax::Image image;
  trax::rt::PixelCamera camera(trax::Camera::fromGlobalMemory(GetCamera()));
  trax::rt::selected::Bvh bvh(GetBVH());
  trax::rt::forEachPixel(image, [&, camera](const trax::rt::Pixel &pixel) {
    Color c = shade(bvh, camera.ray(pixel));
    image.set(pixel.x, pixel.y,
              Color(trax::fmin(c.r, real(1)), trax::fmin(c.g, real(1)),
                    trax::fmin(c.b, real(1))));
  });
}
