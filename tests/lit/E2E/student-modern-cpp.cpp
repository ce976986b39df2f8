// A ray tracer in the modern C++ a newer graphics course teaches: a vector class template
// with constexpr operators and a concept, a constexpr scene in std::array, std::optional
// hits, lambdas handed to std::sort, std::for_each, std::min_element, std::accumulate and
// std::transform, generic lambdas, structured bindings, std::numeric_limits, std::clamp,
// std::span, if constexpr and a fold expression. It must render the same bytes and print the
// same text on trax-sim as with --host.
// RUN: trax-cc %s -o %t.trax
// RUN: trax-sim %t.trax -q --tms 2 --tps 4 --width 32 --height 32 -o %t.sim.ppm > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 2 --tps 4 --width 32 --height 32 -o %t.host.ppm > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// RUN: cmp %t.sim.ppm %t.host.ppm
// RUN: %python %S/Inputs/student_image_stats.py %t.sim.ppm 16,2 16,30 16,16 3,16 28,17 \
// RUN:   | FileCheck %s --check-prefix=IMAGE
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <utility>

#include "trax.hpp"

namespace rt {

template <std::floating_point T> struct Vec3 {
  T x{}, y{}, z{};

  constexpr Vec3 operator+(const Vec3 &o) const {
    return {x + o.x, y + o.y, z + o.z};
  }
  constexpr Vec3 operator-(const Vec3 &o) const {
    return {x - o.x, y - o.y, z - o.z};
  }
  constexpr Vec3 operator*(T s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator*(const Vec3 &o) const {
    return {x * o.x, y * o.y, z * o.z};
  }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 &operator+=(const Vec3 &o) { return *this = *this + o; }
  constexpr auto operator<=>(const Vec3 &) const = default;
};

template <class T> constexpr T dot(const Vec3<T> &a, const Vec3<T> &b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T> Vec3<T> normalize(const Vec3<T> &v) {
  return v * (T(1) / std::sqrt(dot(v, v)));
}

using Vec = Vec3<float>;
using Color = Vec3<float>;

struct Ray {
  Vec origin, dir;
  [[nodiscard]] constexpr Vec at(float t) const { return origin + dir * t; }
};

struct Sphere {
  Vec center;
  float radius;
  Color albedo;
};

struct Hit {
  float t;
  const Sphere *sphere;
};

struct Light {
  Vec position;
  Color intensity;
};

// The smallest root in (tMin, tMax), if any.
constexpr std::optional<float> intersect(const Sphere &s, const Ray &r,
                                         float tMin, float tMax) {
  const Vec oc = r.origin - s.center;
  const float b = dot(oc, r.dir);
  const float c = dot(oc, oc) - s.radius * s.radius;
  const float disc = b * b - c;
  if (disc < 0.0f)
    return std::nullopt;
  const float root = std::sqrt(disc);
  for (float t : {-b - root, -b + root})
    if (t > tMin && t < tMax)
      return t;
  return std::nullopt;
}

template <std::size_t N>
std::optional<Hit>
closestHit(std::span<const Sphere, N> spheres, const Ray &ray,
           float tMax = std::numeric_limits<float>::infinity()) {
  std::optional<Hit> best;
  std::for_each(spheres.begin(), spheres.end(), [&](const Sphere &s) {
    if (auto t = intersect(s, ray, 1e-3f, best ? best->t : tMax))
      best = Hit{*t, &s};
  });
  return best;
}

constexpr std::size_t kSpheres = 4;

constexpr std::array<Sphere, kSpheres> kScene{{
    {{0.0f, -100.5f, -1.0f}, 100.0f, {0.7f, 0.7f, 0.6f}},
    {{0.0f, 0.0f, -1.2f}, 0.5f, {0.9f, 0.25f, 0.2f}},
    {{-1.05f, -0.1f, -1.4f}, 0.4f, {0.2f, 0.8f, 0.3f}},
    {{1.0f, -0.15f, -1.0f}, 0.35f, {0.25f, 0.35f, 0.9f}},
}};

constexpr std::array<Light, 2> kLights{{
    {{-2.0f, 3.0f, 1.0f}, {0.8f, 0.8f, 0.75f}},
    {{2.5f, 1.5f, 0.5f}, {0.25f, 0.25f, 0.35f}},
}};

static_assert(kScene.size() == 4 && kScene[1].radius == 0.5f);

template <class... Ts> constexpr auto sum(Ts... xs) {
  return (xs + ... + 0.0f);
}

template <class T> constexpr T saturate(T v) {
  if constexpr (std::is_same_v<T, Color>)
    return {std::clamp(v.x, 0.0f, 1.0f), std::clamp(v.y, 0.0f, 1.0f),
            std::clamp(v.z, 0.0f, 1.0f)};
  else
    return std::clamp(v, T(0), T(1));
}

Color shade(const Ray &ray) {
  const std::span<const Sphere, kSpheres> scene(kScene);
  const auto hit = closestHit(scene, ray);
  if (!hit) {
    const float t = saturate(0.5f * (ray.dir.y + 1.0f));
    return Color{1.0f, 1.0f, 1.0f} * (1.0f - t) + Color{0.5f, 0.7f, 1.0f} * t;
  }
  const auto &[t, sphere] = *hit;
  const Vec p = ray.at(t);
  const Vec n = (p - sphere->center) * (1.0f / sphere->radius);
  const Color ambient = sphere->albedo * 0.1f;
  return std::accumulate(kLights.begin(), kLights.end(), ambient,
                         [&](Color acc, const Light &light) {
                           const Vec toLight = light.position - p;
                           const float dist = std::sqrt(dot(toLight, toLight));
                           const Vec l = toLight * (1.0f / dist);
                           const float lambert = std::max(dot(n, l), 0.0f);
                           if (lambert > 0.0f &&
                               !closestHit(scene, Ray{p, l}, dist))
                             acc += sphere->albedo * light.intensity * lambert;
                           return acc;
                         });
}

} // namespace rt

void trax_main() {
  using namespace rt;
  trax::Image image;
  const int width = image.width(), height = image.height();

  if (GetThreadID() == 0 && GetCoreID() == 0) {
    // The spheres sorted by their distance from the eye, with a lambda.
    std::array<std::pair<float, int>, kSpheres> order{};
    std::transform(kScene.begin(), kScene.end(), order.begin(),
                   [i = 0](const Sphere &s) mutable {
                     const Vec d = s.center - Vec{0.0f, 0.0f, 1.0f};
                     return std::pair{dot(d, d), i++};
                   });
    std::sort(order.begin(), order.end(),
              [](const auto &a, const auto &b) { return a.first < b.first; });
    printf("nearest first:");
    for (const auto &[d2, index] : order)
      printf(" %d", index);
    printf("\n");
    // CHECK: nearest first: 1 3 2 0
    const auto smallest = std::min_element(
        kScene.begin(), kScene.end(),
        [](const Sphere &a, const Sphere &b) { return a.radius < b.radius; });
    printf("smallest %d r=%.2f sum=%.2f eps=%e\n",
           static_cast<int>(smallest - kScene.begin()), smallest->radius,
           sum(1.0f, 2.5f, 0.25f), std::numeric_limits<float>::epsilon());
    // CHECK-NEXT: smallest 3 r=0.35 sum=3.75 eps=1.192093e-07
  }

  // Four samples per pixel, offsets in a constexpr array.
  constexpr std::array<std::pair<float, float>, 4> offsets{
      {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}}};
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const Vec eye{0.0f, 0.1f, 1.0f};
  for (int pixel = atomicinc(0); pixel < width * height; pixel = atomicinc(0)) {
    const int x = pixel % width, y = pixel / width;
    Color color{};
    std::for_each(offsets.begin(), offsets.end(), [&](const auto &offset) {
      const auto [dx, dy] = offset;
      const float u =
          (2.0f * (static_cast<float>(x) + dx) / static_cast<float>(width) -
           1.0f) *
          aspect;
      const float v =
          2.0f * (static_cast<float>(y) + dy) / static_cast<float>(height) -
          1.0f;
      color += shade(Ray{eye, normalize(Vec{u, v, -1.5f})});
    });
    const Color c = saturate(color * 0.25f);
    image.set(x, y, trax::Color(c.x, c.y, c.z));
  }
}
// Sky, ground, the red sphere in the middle, green on the left, blue on the right.
// IMAGE: size 32 32
// IMAGE-NEXT: distinct 387
// IMAGE-NEXT: pixel 16 2: 160 198 255
// IMAGE-NEXT: pixel 16 30: 166 166 145
// IMAGE-NEXT: pixel 16 16: 141 39 33
// IMAGE-NEXT: pixel 3 16: 44 178 67
// IMAGE-NEXT: pixel 28 17: 54 76 197
