// A ray tracer in the object-oriented style of a C++ course: a Vec3 class with overloaded
// operators (arithmetic, compound assignment, unary minus, [], ==, a friend scalar *),
// abstract Material and Object classes with virtual destructors and pure virtual functions,
// a material that extends another and calls its base, a non-virtual interface, final and
// override, objects holding references to their materials, a Scene that cannot be copied
// (= delete), built from an initializer_list once per thread in a local static (a Meyers
// singleton), materials in local statics, a function object, = default constructors and a
// local-static destructor with a side effect. It must render the same bytes and print the same text on trax-sim as
// with --host.
// RUN: trax-cc %s -o %t.trax
// RUN: trax-sim %t.trax -q --tms 2 --tps 4 --width 32 --height 32 -o %t.sim.ppm > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 2 --tps 4 --width 32 --height 32 -o %t.host.ppm > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// RUN: cmp %t.sim.ppm %t.host.ppm
// RUN: %python %S/Inputs/student_image_stats.py %t.sim.ppm 16,2 16,30 10,16 23,17 \
// RUN:   | FileCheck %s --check-prefix=IMAGE
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "trax.hpp"

class Vec3 {
public:
  Vec3() = default;
  Vec3(float x, float y, float z) : e_{x, y, z} {}

  float x() const { return e_[0]; }
  float y() const { return e_[1]; }
  float z() const { return e_[2]; }
  float operator[](int i) const { return e_[i]; }
  float &operator[](int i) { return e_[i]; }

  Vec3 operator-() const { return Vec3(-e_[0], -e_[1], -e_[2]); }
  Vec3 &operator+=(const Vec3 &v) {
    for (int i = 0; i < 3; ++i)
      e_[i] += v.e_[i];
    return *this;
  }
  Vec3 &operator*=(float s) {
    for (float &c : e_)
      c *= s;
    return *this;
  }
  bool operator==(const Vec3 &v) const {
    return e_[0] == v.e_[0] && e_[1] == v.e_[1] && e_[2] == v.e_[2];
  }

  float length() const { return std::sqrt(dot(*this)); }
  float dot(const Vec3 &v) const {
    return e_[0] * v.e_[0] + e_[1] * v.e_[1] + e_[2] * v.e_[2];
  }

  friend Vec3 operator+(Vec3 a, const Vec3 &b) { return a += b; }
  friend Vec3 operator-(const Vec3 &a, const Vec3 &b) { return a + (-b); }
  friend Vec3 operator*(Vec3 v, float s) { return v *= s; }
  friend Vec3 operator*(float s, const Vec3 &v) { return v * s; }
  friend Vec3 operator*(const Vec3 &a, const Vec3 &b) {
    return Vec3(a[0] * b[0], a[1] * b[1], a[2] * b[2]);
  }
  friend Vec3 operator/(const Vec3 &v, float s) { return v * (1.0f / s); }

private:
  float e_[3] = {0.0f, 0.0f, 0.0f};
};

using Color = Vec3;

inline Vec3 unit(const Vec3 &v) { return v / v.length(); }

struct Ray {
  Vec3 origin, direction;
  Vec3 at(float t) const { return origin + t * direction; }
};

class Material;

struct HitInfo {
  float t = 0.0f;
  Vec3 point, normal;
  const Material *material = nullptr;
};

class Scene;

class Material {
public:
  virtual ~Material() = default;
  // Non-virtual interface: every material adds the ambient term.
  Color shade(const HitInfo &hit, const Ray &ray, const Scene &scene,
              int depth) const {
    return ambient() + direct(hit, ray, scene, depth);
  }
  virtual const char *name() const = 0;

protected:
  virtual Color ambient() const { return Color(0.05f, 0.05f, 0.05f); }
  virtual Color direct(const HitInfo &hit, const Ray &ray, const Scene &scene,
                       int depth) const = 0;
};

class Object {
public:
  explicit Object(const Material &material) : material_(material) {}
  Object(const Object &) = delete;
  Object &operator=(const Object &) = delete;
  virtual ~Object() = default;

  virtual bool hit(const Ray &ray, float tMin, float tMax,
                   HitInfo &info) const = 0;
  const Material &material() const { return material_; }

private:
  const Material &material_;
};

class Sphere final : public Object {
public:
  Sphere(const Vec3 &center, float radius, const Material &material)
      : Object(material), center_(center), radius_(radius) {}

  bool hit(const Ray &ray, float tMin, float tMax,
           HitInfo &info) const override {
    Vec3 oc = ray.origin - center_;
    float b = oc.dot(ray.direction);
    float c = oc.dot(oc) - radius_ * radius_;
    float disc = b * b - c;
    if (disc < 0.0f)
      return false;
    float root = std::sqrt(disc);
    float t = -b - root;
    if (t <= tMin || t >= tMax)
      t = -b + root;
    if (t <= tMin || t >= tMax)
      return false;
    info.t = t;
    info.point = ray.at(t);
    info.normal = (info.point - center_) / radius_;
    info.material = &material();
    return true;
  }

private:
  Vec3 center_;
  float radius_;
};

class Scene {
public:
  static constexpr int kMaxObjects = 8;

  Scene(std::initializer_list<const Object *> objects, const Vec3 &light)
      : light_(light) {
    for (const Object *object : objects)
      objects_[count_++] = object;
  }
  Scene(const Scene &) = delete;
  Scene &operator=(const Scene &) = delete;

  const Vec3 &light() const { return light_; }
  int size() const { return count_; }
  const Object &operator[](int i) const { return *objects_[i]; }

  bool hit(const Ray &ray, float tMin, float tMax, HitInfo &info) const {
    bool found = false;
    for (int i = 0; i < count_; ++i)
      if (objects_[i]->hit(ray, tMin, tMax, info)) {
        found = true;
        tMax = info.t;
      }
    return found;
  }

  Color trace(const Ray &ray, int depth) const {
    HitInfo info;
    if (hit(ray, 1e-3f, FLOAT_MAX, info))
      return info.material->shade(info, ray, *this, depth);
    float t = 0.5f * (ray.direction.y() + 1.0f);
    return (1.0f - t) * Color(1.0f, 1.0f, 1.0f) + t * Color(0.4f, 0.6f, 1.0f);
  }

  bool inShadow(const Vec3 &point) const {
    Vec3 toLight = light_ - point;
    float distance = toLight.length();
    HitInfo ignored;
    return hit(Ray{point, toLight / distance}, 1e-3f, distance, ignored);
  }

private:
  const Object *objects_[kMaxObjects] = {};
  int count_ = 0;
  Vec3 light_;
};

class Lambert : public Material {
public:
  explicit Lambert(const Color &albedo) : albedo_(albedo) {}
  const char *name() const override { return "lambert"; }

protected:
  Color direct(const HitInfo &hit, const Ray &, const Scene &scene,
               int) const override {
    if (scene.inShadow(hit.point))
      return Color();
    Vec3 l = unit(scene.light() - hit.point);
    float cosine = hit.normal.dot(l);
    return cosine > 0.0f ? albedo_ * cosine : Color();
  }
  const Color &albedo() const { return albedo_; }

private:
  Color albedo_;
};

// A Lambert surface with a highlight: extends its base's direct term.
class Phong : public Lambert {
public:
  Phong(const Color &albedo, float exponent)
      : Lambert(albedo), exponent_(exponent) {}
  const char *name() const override { return "phong"; }

protected:
  Color direct(const HitInfo &hit, const Ray &ray, const Scene &scene,
               int depth) const override {
    Color color = Lambert::direct(hit, ray, scene, depth);
    if (color == Color())
      return color;
    Vec3 l = unit(scene.light() - hit.point);
    Vec3 h = unit(l - ray.direction);
    float s = std::pow(std::fmax(hit.normal.dot(h), 0.0f), exponent_);
    return color + Color(s, s, s) * 0.6f;
  }

private:
  float exponent_;
};

class Mirror final : public Material {
public:
  explicit Mirror(const Color &tint) : tint_(tint) {}
  const char *name() const override { return "mirror"; }

protected:
  Color ambient() const override { return Color(); }
  Color direct(const HitInfo &hit, const Ray &ray, const Scene &scene,
               int depth) const override {
    if (depth >= 2)
      return Color();
    Vec3 d = ray.direction;
    Vec3 reflected = d - 2.0f * d.dot(hit.normal) * hit.normal;
    return tint_ * scene.trace(Ray{hit.point, reflected}, depth + 1);
  }

private:
  Color tint_;
};

// A function object: clamps and applies a gamma of 2.
struct ToneMap {
  float operator()(float c) const { return std::sqrt(c < 1.0f ? c : 1.0f); }
};

// Materials and the scene in local statics: each TRaX thread builds its own copy the first
// time it asks for it.
const Material &red() {
  static const Phong material(Color(0.8f, 0.2f, 0.15f), 40.0f);
  return material;
}
const Material &ground() {
  static const Lambert material(Color(0.6f, 0.6f, 0.55f));
  return material;
}
const Material &mirror() {
  static const Mirror material(Color(0.85f, 0.9f, 0.95f));
  return material;
}

struct Goodbye {
  ~Goodbye() {
    if (GetThreadID() == 0 && GetCoreID() == 0)
      printf("thread 0 done\n");
  }
};

const Scene &theScene() {
  static const Sphere floor(Vec3(0.0f, -100.5f, -1.0f), 100.0f, ground());
  static const Sphere ball(Vec3(-0.55f, 0.0f, -1.3f), 0.5f, red());
  static const Sphere glass(Vec3(0.6f, -0.05f, -1.1f), 0.45f, mirror());
  static const Scene scene({&floor, &ball, &glass}, Vec3(-1.5f, 2.5f, 1.0f));
  return scene;
}

void trax_main() {
  static const Goodbye goodbye;
  const Scene &scene = theScene();
  trax::Image image;
  const int width = image.width(), height = image.height();

  if (GetThreadID() == 0 && GetCoreID() == 0) {
    printf("%d objects:", scene.size());
    for (int i = 0; i < scene.size(); ++i)
      printf(" %s", scene[i].material().name());
    printf("\n");
    // CHECK: 3 objects: lambert phong mirror
    Vec3 v(1.0f, 2.0f, 3.0f);
    v[1] = 4.0f;
    printf("v = (%.1f, %.1f, %.1f) |v| = %.4f same %d\n", v.x(), v.y(), v.z(),
           v.length(), static_cast<int>(v == Vec3(1.0f, 4.0f, 3.0f)));
    // CHECK-NEXT: v = (1.0, 4.0, 3.0) |v| = 5.0990 same 1
  }

  const ToneMap tone;
  const Vec3 eye(0.0f, 0.2f, 1.0f);
  for (int pixel = atomicinc(0); pixel < width * height; pixel = atomicinc(0)) {
    int x = pixel % width, y = pixel / width;
    float u =
        2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(width) -
        1.0f;
    float v =
        2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(height) -
        1.0f;
    Color c = scene.trace(Ray{eye, unit(Vec3(u, v - 0.15f, -1.4f))}, 0);
    image.set(x, y, trax::Color(tone(c[0]), tone(c[1]), tone(c[2])));
  }
  // CHECK-NEXT: thread 0 done
}
// Sky, ground, the red Phong ball on the left, the mirror ball on the right (sky in it).
// IMAGE: size 32 32
// IMAGE-NEXT: distinct 236
// IMAGE-NEXT: pixel 16 2: 192 215 255
// IMAGE-NEXT: pixel 16 30: 192 192 185
// IMAGE-NEXT: pixel 10 16: 158 93 86
// IMAGE-NEXT: pixel 23 17: 171 176 174
