// A ray tracer written the way a graphics course teaches it with GLM: a Shape
// base class with a virtual destructor and a pure virtual intersect, Sphere,
// Plane and Triangle, a look-at camera, a point light with hard shadows,
// Blinn-Phong highlights and one mirror bounce. Each thread takes pixels with
// atomicinc and writes them with the runtime's frame buffer (trax::Image).
// bench/codegen/glm_vs_native.py compares it with glm-raytracer-native.cpp, the
// same program on the runtime's own Vector/Point/Color.
#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdio.h>

#include "trax.hpp"

namespace {

constexpr float kEpsilon = 1e-3f;
constexpr int kMaxDepth = 1; // one reflection bounce

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;

  glm::vec3 at(float t) const { return origin + t * direction; }
};

struct Material {
  glm::vec3 color;
  float reflectivity;
};

class Shape;

struct HitRecord {
  float t;
  glm::vec3 normal;
  const Shape *shape;
};

class Shape {
public:
  explicit Shape(const Material &material) : material_(material) {}
  virtual ~Shape() = default;

  virtual bool intersect(const Ray &ray, float tMin, float tMax,
                         HitRecord &hit) const = 0;
  // The colour at a point of the surface (textures override it).
  virtual glm::vec3 albedo(const glm::vec3 &) const { return material_.color; }
  float reflectivity() const { return material_.reflectivity; }

protected:
  Material material_;
};

class Sphere : public Shape {
public:
  Sphere(const glm::vec3 &center, float radius, const Material &material)
      : Shape(material), center_(center), radius_(radius) {}

  bool intersect(const Ray &ray, float tMin, float tMax,
                 HitRecord &hit) const override {
    glm::vec3 oc = ray.origin - center_;
    float a = glm::dot(ray.direction, ray.direction);
    float halfB = glm::dot(oc, ray.direction);
    float c = glm::dot(oc, oc) - radius_ * radius_;
    float discriminant = halfB * halfB - a * c;
    if (discriminant < 0.0f)
      return false;
    float root = std::sqrt(discriminant);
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
  glm::vec3 center_;
  float radius_;
};

// An infinite plane with a checkerboard texture.
class Plane : public Shape {
public:
  Plane(const glm::vec3 &point, const glm::vec3 &normal,
        const Material &material)
      : Shape(material), point_(point), normal_(glm::normalize(normal)) {}

  bool intersect(const Ray &ray, float tMin, float tMax,
                 HitRecord &hit) const override {
    float denom = glm::dot(normal_, ray.direction);
    if (std::abs(denom) < 1e-6f)
      return false;
    float t = glm::dot(point_ - ray.origin, normal_) / denom;
    if (t <= tMin || t >= tMax)
      return false;
    hit.t = t;
    hit.normal = normal_;
    hit.shape = this;
    return true;
  }

  glm::vec3 albedo(const glm::vec3 &p) const override {
    int check =
        static_cast<int>(std::floor(p.x)) + static_cast<int>(std::floor(p.z));
    return (check & 1) ? material_.color * 0.35f : material_.color;
  }

private:
  glm::vec3 point_;
  glm::vec3 normal_;
};

// Moeller-Trumbore.
class Triangle : public Shape {
public:
  Triangle(const glm::vec3 &a, const glm::vec3 &b, const glm::vec3 &c,
           const Material &material)
      : Shape(material), a_(a), edge1_(b - a), edge2_(c - a),
        normal_(glm::normalize(glm::cross(edge1_, edge2_))) {}

  bool intersect(const Ray &ray, float tMin, float tMax,
                 HitRecord &hit) const override {
    glm::vec3 p = glm::cross(ray.direction, edge2_);
    float det = glm::dot(edge1_, p);
    if (std::abs(det) < std::numeric_limits<float>::epsilon())
      return false;
    float invDet = 1.0f / det;
    glm::vec3 s = ray.origin - a_;
    float u = glm::dot(s, p) * invDet;
    if (u < 0.0f || u > 1.0f)
      return false;
    glm::vec3 q = glm::cross(s, edge1_);
    float v = glm::dot(ray.direction, q) * invDet;
    if (v < 0.0f || u + v > 1.0f)
      return false;
    float t = glm::dot(edge2_, q) * invDet;
    if (t <= tMin || t >= tMax)
      return false;
    hit.t = t;
    hit.normal = normal_;
    hit.shape = this;
    return true;
  }

private:
  glm::vec3 a_, edge1_, edge2_, normal_;
};

class Camera {
public:
  Camera(const glm::vec3 &eye, const glm::vec3 &target, const glm::vec3 &up,
         float fovDegrees, float aspect)
      : eye_(eye) {
    forward_ = glm::normalize(target - eye);
    right_ = glm::normalize(glm::cross(forward_, up));
    up_ = glm::cross(right_, forward_);
    halfHeight_ = glm::tan(glm::radians(fovDegrees) * 0.5f);
    halfWidth_ = aspect * halfHeight_;
  }

  // u, v in [-1, 1], v = -1 at the bottom of the image.
  Ray generateRay(float u, float v) const {
    glm::vec3 dir =
        forward_ + (u * halfWidth_) * right_ + (v * halfHeight_) * up_;
    return {eye_, glm::normalize(dir)};
  }

private:
  glm::vec3 eye_, forward_, right_, up_;
  float halfWidth_, halfHeight_;
};

constexpr int kShapeCount = 7;

struct Scene {
  std::array<const Shape *, kShapeCount> shapes;
  glm::vec3 lightPosition;
  glm::vec3 lightColor;
  glm::vec3 ambient;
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

glm::vec3 sky(const Ray &ray) {
  float t = 0.5f * (ray.direction.y + 1.0f);
  return glm::mix(glm::vec3(1.0f), glm::vec3(0.5f, 0.7f, 1.0f), t);
}

glm::vec3 trace(const Scene &scene, const Ray &ray, int depth) {
  HitRecord hit;
  if (!hitScene(scene, ray, kEpsilon, FLOAT_MAX, hit))
    return sky(ray);

  glm::vec3 p = ray.at(hit.t);
  glm::vec3 n = hit.normal;
  if (glm::dot(n, ray.direction) > 0.0f) // the side the ray sees
    n = -n;
  glm::vec3 albedo = hit.shape->albedo(p);
  glm::vec3 color = scene.ambient * albedo;

  glm::vec3 toLight = scene.lightPosition - p;
  float distance = glm::length(toLight);
  glm::vec3 l = toLight / distance;
  float diffuse = std::max(glm::dot(n, l), 0.0f);
  if (diffuse > 0.0f) {
    Ray shadowRay{p + n * kEpsilon, l};
    HitRecord blocker;
    if (!hitScene(scene, shadowRay, 0.0f, distance, blocker)) {
      glm::vec3 h = glm::normalize(l - ray.direction);
      float specular = std::pow(std::max(glm::dot(n, h), 0.0f), 32.0f);
      color +=
          scene.lightColor * (albedo * diffuse + glm::vec3(0.5f * specular));
    }
  }

  float reflectivity = hit.shape->reflectivity();
  if (depth < kMaxDepth && reflectivity > 0.0f) {
    Ray reflected{p + n * kEpsilon, glm::reflect(ray.direction, n)};
    color = glm::mix(color, trace(scene, reflected, depth + 1), reflectivity);
  }
  return color;
}

} // namespace

void trax_main() {
  trax::Image image;
  const int width = image.width();
  const int height = image.height();

  Plane ground(glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f),
               {glm::vec3(0.9f, 0.9f, 0.85f), 0.0f});
  Sphere mirrorBall(glm::vec3(-0.7f, 0.0f, 0.0f), 1.0f,
                    {glm::vec3(0.9f, 0.3f, 0.25f), 0.4f});
  Sphere small(glm::vec3(1.3f, -0.6f, 1.2f), 0.4f,
               {glm::vec3(0.2f, 0.4f, 0.9f), 0.0f});
  // A tetrahedron to the right.
  glm::vec3 apex(1.6f, 0.6f, -0.6f);
  glm::vec3 b0(0.9f, -1.0f, -0.1f), b1(2.4f, -1.0f, 0.0f),
      b2(1.6f, -1.0f, -1.5f);
  Material green{glm::vec3(0.25f, 0.8f, 0.3f), 0.0f};
  Triangle face0(b0, b1, apex, green);
  Triangle face1(b1, b2, apex, green);
  Triangle face2(b2, b0, apex, green);
  Triangle bottom(b0, b2, b1, green);

  Scene scene{{&ground, &mirrorBall, &small, &face0, &face1, &face2, &bottom},
              glm::vec3(-3.0f, 5.0f, 4.0f),
              glm::vec3(1.0f),
              glm::vec3(0.12f)};

  float aspect = static_cast<float>(width) / static_cast<float>(height);
  Camera camera(glm::vec3(0.0f, 0.8f, 5.0f), glm::vec3(0.2f, -0.2f, 0.0f),
                glm::vec3(0.0f, 1.0f, 0.0f), 45.0f, aspect);

  if (GetThreadID() == 0 && GetCoreID() == 0)
    printf("glm-raytracer: %d x %d pixels, %d shapes\n", width, height,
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
    glm::vec3 color =
        glm::clamp(trace(scene, camera.generateRay(u, v), 0), 0.0f, 1.0f);
    image.set(x, y, trax::Color(color.r, color.g, color.b));
  }
}
