// glm-raytracer.cpp written with the runtime's own trax::Vector, trax::Point,
// trax::Color and trax::Ray instead of GLM: the same classes, scene, camera
// and shading, operation for operation, so that
// bench/codegen/glm_vs_native.py can show what GLM costs. Where the two
// libraries define an operation differently the runtime's definition is used,
// as its users would: normalized() multiplies by rsqrt (GLM: by 1 / sqrt),
// Vector / s multiplies by 1 / s (GLM divides each component), clamp is fmin /
// fmax (GLM compares and selects).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdio.h>

#include "trax.hpp"

using trax::Color;
using trax::Point;
using trax::Ray;
using trax::Vector;

namespace {

constexpr float kEpsilon = 1e-3f;
constexpr int kMaxDepth = 1; // one reflection bounce

struct Material {
  Color color;
  float reflectivity;
};

class Shape;

struct HitRecord {
  float t;
  Vector normal;
  const Shape *shape;
};

class Shape {
public:
  explicit Shape(const Material &material) : material_(material) {}
  virtual ~Shape() = default;

  virtual bool intersect(const Ray &ray, float tMin, float tMax,
                         HitRecord &hit) const = 0;
  // The colour at a point of the surface (textures override it).
  virtual Color albedo(const Point &) const { return material_.color; }
  float reflectivity() const { return material_.reflectivity; }

protected:
  Material material_;
};

class Sphere : public Shape {
public:
  Sphere(const Point &center, float radius, const Material &material)
      : Shape(material), center_(center), radius_(radius) {}

  bool intersect(const Ray &ray, float tMin, float tMax,
                 HitRecord &hit) const override {
    Vector oc = ray.origin - center_;
    float a = ray.direction.dot(ray.direction);
    float halfB = oc.dot(ray.direction);
    float c = oc.dot(oc) - radius_ * radius_;
    float discriminant = halfB * halfB - a * c;
    if (discriminant < 0.0f)
      return false;
    float root = trax::sqrt(discriminant);
    float t = (-halfB - root) / a;
    if (t <= tMin || t >= tMax) {
      t = (-halfB + root) / a;
      if (t <= tMin || t >= tMax)
        return false;
    }
    hit.t = t;
    hit.normal = (ray.at(t) - center_) / radius_;
    hit.shape = this;
    return true;
  }

private:
  Point center_;
  float radius_;
};

// An infinite plane with a checkerboard texture.
class Plane : public Shape {
public:
  Plane(const Point &point, const Vector &normal, const Material &material)
      : Shape(material), point_(point), normal_(normal.normalized()) {}

  bool intersect(const Ray &ray, float tMin, float tMax,
                 HitRecord &hit) const override {
    float denom = normal_.dot(ray.direction);
    if (std::abs(denom) < 1e-6f)
      return false;
    float t = (point_ - ray.origin).dot(normal_) / denom;
    if (t <= tMin || t >= tMax)
      return false;
    hit.t = t;
    hit.normal = normal_;
    hit.shape = this;
    return true;
  }

  Color albedo(const Point &p) const override {
    int check =
        static_cast<int>(std::floor(p.x)) + static_cast<int>(std::floor(p.z));
    return (check & 1) ? material_.color * 0.35f : material_.color;
  }

private:
  Point point_;
  Vector normal_;
};

// Moeller-Trumbore.
class Triangle : public Shape {
public:
  Triangle(const Point &a, const Point &b, const Point &c,
           const Material &material)
      : Shape(material), a_(a), edge1_(b - a), edge2_(c - a),
        normal_(edge1_.cross(edge2_).normalized()) {}

  bool intersect(const Ray &ray, float tMin, float tMax,
                 HitRecord &hit) const override {
    Vector p = ray.direction.cross(edge2_);
    float det = edge1_.dot(p);
    if (std::abs(det) < std::numeric_limits<float>::epsilon())
      return false;
    float invDet = 1.0f / det;
    Vector s = ray.origin - a_;
    float u = s.dot(p) * invDet;
    if (u < 0.0f || u > 1.0f)
      return false;
    Vector q = s.cross(edge1_);
    float v = ray.direction.dot(q) * invDet;
    if (v < 0.0f || u + v > 1.0f)
      return false;
    float t = edge2_.dot(q) * invDet;
    if (t <= tMin || t >= tMax)
      return false;
    hit.t = t;
    hit.normal = normal_;
    hit.shape = this;
    return true;
  }

private:
  Point a_;
  Vector edge1_, edge2_, normal_;
};

class Camera {
public:
  Camera(const Point &eye, const Point &target, const Vector &up,
         float fovDegrees, float aspect)
      : eye_(eye) {
    forward_ = (target - eye).normalized();
    right_ = forward_.cross(up).normalized();
    up_ = right_.cross(forward_);
    halfHeight_ = trax::tan(fovDegrees * (trax::realPi / 180.0f) * 0.5f);
    halfWidth_ = aspect * halfHeight_;
  }

  // u, v in [-1, 1], v = -1 at the bottom of the image.
  Ray generateRay(float u, float v) const {
    Vector dir = forward_ + right_ * (u * halfWidth_) + up_ * (v * halfHeight_);
    return {eye_, dir.normalized()};
  }

private:
  Point eye_;
  Vector forward_, right_, up_;
  float halfWidth_, halfHeight_;
};

constexpr int kShapeCount = 7;

struct Scene {
  std::array<const Shape *, kShapeCount> shapes;
  Point lightPosition;
  Color lightColor;
  Color ambient;
};

bool hitScene(const Scene &scene, const Ray &ray, float tMin, float tMax,
              HitRecord &closest) {
  bool hitAnything = false;
  float closestSoFar = tMax;
  for (const Shape *shape : scene.shapes) {
    HitRecord hit;
    if (shape->intersect(ray, tMin, closestSoFar, hit)) {
      hitAnything = true;
      closestSoFar = hit.t;
      closest = hit;
    }
  }
  return hitAnything;
}

Color mix(const Color &a, const Color &b, float t) {
  return a * (1.0f - t) + b * t;
}

Color sky(const Ray &ray) {
  float t = 0.5f * (ray.direction.y + 1.0f);
  return mix(Color(1.0f, 1.0f, 1.0f), Color(0.5f, 0.7f, 1.0f), t);
}

Vector reflect(const Vector &d, const Vector &n) {
  return d - n * n.dot(d) * 2.0f;
}

Color trace(const Scene &scene, const Ray &ray, int depth) {
  HitRecord hit;
  if (!hitScene(scene, ray, kEpsilon, FLOAT_MAX, hit))
    return sky(ray);

  Point p = ray.at(hit.t);
  Vector n = hit.normal;
  if (n.dot(ray.direction) > 0.0f) // the side the ray sees
    n = -n;
  Color albedo = hit.shape->albedo(p);
  Color color = scene.ambient * albedo;

  Vector toLight = scene.lightPosition - p;
  float distance = toLight.length();
  Vector l = toLight / distance;
  float diffuse = std::max(n.dot(l), 0.0f);
  if (diffuse > 0.0f) {
    Ray shadowRay{p + n * kEpsilon, l};
    HitRecord blocker;
    if (!hitScene(scene, shadowRay, 0.0f, distance, blocker)) {
      Vector h = (l - ray.direction).normalized();
      float specular = std::pow(std::max(n.dot(h), 0.0f), 32.0f);
      float highlight = 0.5f * specular;
      color += scene.lightColor *
               (albedo * diffuse + Color(highlight, highlight, highlight));
    }
  }

  float reflectivity = hit.shape->reflectivity();
  if (depth < kMaxDepth && reflectivity > 0.0f) {
    Ray reflected{p + n * kEpsilon, reflect(ray.direction, n)};
    color = mix(color, trace(scene, reflected, depth + 1), reflectivity);
  }
  return color;
}

} // namespace

void trax_main() {
  trax::Image image;
  const int width = image.width();
  const int height = image.height();

  Plane ground(Point(0.0f, -1.0f, 0.0f), Vector(0.0f, 1.0f, 0.0f),
               {Color(0.9f, 0.9f, 0.85f), 0.0f});
  Sphere mirrorBall(Point(-0.7f, 0.0f, 0.0f), 1.0f,
                    {Color(0.9f, 0.3f, 0.25f), 0.4f});
  Sphere small(Point(1.3f, -0.6f, 1.2f), 0.4f, {Color(0.2f, 0.4f, 0.9f), 0.0f});
  // A tetrahedron to the right.
  Point apex(1.6f, 0.6f, -0.6f);
  Point b0(0.9f, -1.0f, -0.1f), b1(2.4f, -1.0f, 0.0f), b2(1.6f, -1.0f, -1.5f);
  Material green{Color(0.25f, 0.8f, 0.3f), 0.0f};
  Triangle face0(b0, b1, apex, green);
  Triangle face1(b1, b2, apex, green);
  Triangle face2(b2, b0, apex, green);
  Triangle bottom(b0, b2, b1, green);

  Scene scene{{&ground, &mirrorBall, &small, &face0, &face1, &face2, &bottom},
              Point(-3.0f, 5.0f, 4.0f),
              Color(1.0f, 1.0f, 1.0f),
              Color(0.12f, 0.12f, 0.12f)};

  float aspect = static_cast<float>(width) / static_cast<float>(height);
  Camera camera(Point(0.0f, 0.8f, 5.0f), Point(0.2f, -0.2f, 0.0f),
                Vector(0.0f, 1.0f, 0.0f), 45.0f, aspect);

  if (GetThreadID() == 0 && GetCoreID() == 0)
    printf("glm-raytracer-native: %d x %d pixels, %d shapes\n", width, height,
           static_cast<int>(scene.shapes.size()));

  for (int pixel = atomicinc(0); pixel < width * height; pixel = atomicinc(0)) {
    int x = pixel % width;
    int y = pixel / width;
    float u =
        2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(width) -
        1.0f;
    float v =
        2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(height) -
        1.0f;
    Color c = trace(scene, camera.generateRay(u, v), 0);
    image.set(x, y,
              Color(trax::clamp(c.r, 0.0f, 1.0f), trax::clamp(c.g, 0.0f, 1.0f),
                    trax::clamp(c.b, 0.0f, 1.0f)));
  }
}
