// A "Ray Tracing in One Weekend" port, written as a student copies the book (vec3 with its
// operators, an abstract hittable with a virtual destructor, hittable_list, `auto`, a global
// `const float infinity` from std::numeric_limits, std::sqrt, std::fmax, std::clamp): renders on
// trax-sim and gives the same bytes with --host. (`infinity` clashed with picolibc's BSD
// infinity() function until math.h renamed it.)
// RUN: trax-cc -O2 %s -o %t.trax
// RUN: trax-sim %t.trax -q --tms 2 --tps 4 --width 64 --height 36 -o %t.sim.ppm | FileCheck %s
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 2 --tps 4 --width 64 --height 36 -o %t.host.ppm | FileCheck %s
// RUN: cmp %t.sim.ppm %t.host.ppm
// RUN: %python %S/Inputs/student_image_stats.py %t.sim.ppm 32,18 32,2 32,34 \
// RUN:   | FileCheck %s --check-prefix=IMAGE
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
// CHECK: rendered 64x36
#include <cmath>
#include <limits>
#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include "trax.hpp"

using std::sqrt;

class vec3 {
public:
  float e[3];
  vec3() : e{0, 0, 0} {}
  vec3(float e0, float e1, float e2) : e{e0, e1, e2} {}
  float x() const { return e[0]; }
  float y() const { return e[1]; }
  float z() const { return e[2]; }
  vec3 operator-() const { return vec3(-e[0], -e[1], -e[2]); }
  float operator[](int i) const { return e[i]; }
  vec3 &operator+=(const vec3 &v) { e[0] += v.e[0]; e[1] += v.e[1]; e[2] += v.e[2]; return *this; }
  vec3 &operator*=(float t) { e[0] *= t; e[1] *= t; e[2] *= t; return *this; }
  float length() const { return sqrt(length_squared()); }
  float length_squared() const { return e[0] * e[0] + e[1] * e[1] + e[2] * e[2]; }
};
using point3 = vec3;
using color = vec3;
inline vec3 operator+(const vec3 &u, const vec3 &v) { return vec3(u.e[0] + v.e[0], u.e[1] + v.e[1], u.e[2] + v.e[2]); }
inline vec3 operator-(const vec3 &u, const vec3 &v) { return vec3(u.e[0] - v.e[0], u.e[1] - v.e[1], u.e[2] - v.e[2]); }
inline vec3 operator*(const vec3 &u, const vec3 &v) { return vec3(u.e[0] * v.e[0], u.e[1] * v.e[1], u.e[2] * v.e[2]); }
inline vec3 operator*(float t, const vec3 &v) { return vec3(t * v.e[0], t * v.e[1], t * v.e[2]); }
inline vec3 operator/(const vec3 &v, float t) { return (1 / t) * v; }
inline float dot(const vec3 &u, const vec3 &v) { return u.e[0] * v.e[0] + u.e[1] * v.e[1] + u.e[2] * v.e[2]; }
inline vec3 unit_vector(const vec3 &v) { return v / v.length(); }

class ray {
public:
  ray() {}
  ray(const point3 &origin, const vec3 &direction) : orig(origin), dir(direction) {}
  const point3 &origin() const { return orig; }
  const vec3 &direction() const { return dir; }
  point3 at(float t) const { return orig + t * dir; }
private:
  point3 orig;
  vec3 dir;
};

struct hit_record {
  point3 p;
  vec3 normal;
  float t;
  bool front_face;
  void set_face_normal(const ray &r, const vec3 &outward_normal) {
    front_face = dot(r.direction(), outward_normal) < 0;
    normal = front_face ? outward_normal : -outward_normal;
  }
};

class hittable {
public:
  virtual ~hittable() = default;
  virtual bool hit(const ray &r, float ray_tmin, float ray_tmax, hit_record &rec) const = 0;
};

class sphere : public hittable {
public:
  sphere(const point3 &center, float radius) : center(center), radius(std::fmax(0.0f, radius)) {}
  bool hit(const ray &r, float ray_tmin, float ray_tmax, hit_record &rec) const override {
    vec3 oc = center - r.origin();
    auto a = r.direction().length_squared();
    auto h = dot(r.direction(), oc);
    auto c = oc.length_squared() - radius * radius;
    auto discriminant = h * h - a * c;
    if (discriminant < 0) return false;
    auto sqrtd = std::sqrt(discriminant);
    auto root = (h - sqrtd) / a;
    if (root <= ray_tmin || ray_tmax <= root) {
      root = (h + sqrtd) / a;
      if (root <= ray_tmin || ray_tmax <= root) return false;
    }
    rec.t = root;
    rec.p = r.at(rec.t);
    rec.set_face_normal(r, (rec.p - center) / radius);
    return true;
  }
private:
  point3 center;
  float radius;
};

class hittable_list : public hittable {
public:
  const hittable *objects[8];
  int count = 0;
  void add(const hittable &object) { objects[count++] = &object; }
  bool hit(const ray &r, float ray_tmin, float ray_tmax, hit_record &rec) const override {
    hit_record temp_rec;
    bool hit_anything = false;
    auto closest_so_far = ray_tmax;
    for (int i = 0; i < count; ++i) {
      if (objects[i]->hit(r, ray_tmin, closest_so_far, temp_rec)) {
        hit_anything = true;
        closest_so_far = temp_rec.t;
        rec = temp_rec;
      }
    }
    return hit_anything;
  }
};

const float infinity = std::numeric_limits<float>::infinity();

color ray_color(const ray &r, const hittable &world) {
  hit_record rec;
  if (world.hit(r, 0, infinity, rec))
    return 0.5f * (rec.normal + color(1, 1, 1));
  vec3 unit_direction = unit_vector(r.direction());
  auto a = 0.5f * (unit_direction.y() + 1.0f);
  return (1.0f - a) * color(1.0f, 1.0f, 1.0f) + a * color(0.5f, 0.7f, 1.0f);
}

void trax_main() {
  const int image_width = GetXRes(), image_height = GetYRes();
  sphere s1(point3(0, 0, -1), 0.5f), s2(point3(0, -100.5f, -1), 100);
  hittable_list world;
  world.add(s1);
  world.add(s2);
  auto focal_length = 1.0f;
  auto viewport_height = 2.0f;
  auto viewport_width = viewport_height * (float(image_width) / image_height);
  auto camera_center = point3(0, 0, 0);
  auto viewport_u = vec3(viewport_width, 0, 0);
  auto viewport_v = vec3(0, -viewport_height, 0);
  auto pixel_delta_u = viewport_u / image_width;
  auto pixel_delta_v = viewport_v / image_height;
  auto viewport_upper_left = camera_center - vec3(0, 0, focal_length) - viewport_u / 2 - viewport_v / 2;
  auto pixel00_loc = viewport_upper_left + 0.5f * (pixel_delta_u + pixel_delta_v);
  int fb = GetFrameBuffer();
  for (int pix = atomicinc(0); pix < image_width * image_height; pix = atomicinc(0)) {
    int i = pix % image_width, j = pix / image_width;
    auto pixel_center = pixel00_loc + (float(i) * pixel_delta_u) + (float(j) * pixel_delta_v);
    ray r(camera_center, pixel_center - camera_center);
    color c = ray_color(r, world);
    int y = image_height - 1 - j;
    storef(std::clamp(c.x(), 0.0f, 1.0f), fb, 3 * (y * image_width + i));
    storef(std::clamp(c.y(), 0.0f, 1.0f), fb, 3 * (y * image_width + i) + 1);
    storef(std::clamp(c.z(), 0.0f, 1.0f), fb, 3 * (y * image_width + i) + 2);
  }
  if (GetThreadID() == 0) printf("rendered %dx%d\n", image_width, image_height);
}

// The sphere's normal shading at the centre, sky blue at the top, the green ground below.
// IMAGE: size 64 36
// IMAGE: pixel 32 18: 131 124 255
// IMAGE: pixel 32 2: 150 192 255
// IMAGE: pixel 32 34: 128 255 128
