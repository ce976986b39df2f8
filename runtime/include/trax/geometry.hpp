// The modern TRaX API: affine geometry kept honest (a Point is a place, a
// Vector a displacement: point - point = vector, point + vector = point, point
// + point does not compile), colours, rays, spheres, a pinhole camera, the
// frame buffer and typed access to global memory. Everything is passed by const
// reference (the stack is a small local store) and inlines to plain float
// arithmetic. The scalar is trax::real (trax/real.hpp): float, or double in a
// --reference build.
#pragma once

#include "trax/global.hpp"
#include "trax/math.hpp"
#include "trax/real.hpp"

namespace trax {

struct Vector {
  real x = 0, y = 0, z = 0;
  constexpr Vector() = default;
  constexpr Vector(real x, real y, real z) : x(x), y(y), z(z) {}

  constexpr Vector operator+(const Vector &v) const {
    return {x + v.x, y + v.y, z + v.z};
  }
  constexpr Vector operator-(const Vector &v) const {
    return {x - v.x, y - v.y, z - v.z};
  }
  constexpr Vector operator-() const { return {-x, -y, -z}; }
  constexpr Vector operator*(real s) const { return {x * s, y * s, z * s}; }
  constexpr Vector operator/(real s) const { return *this * (real(1) / s); }
  constexpr Vector &operator+=(const Vector &v) { return *this = *this + v; }
  constexpr Vector &operator-=(const Vector &v) { return *this = *this - v; }
  constexpr Vector &operator*=(real s) { return *this = *this * s; }

  constexpr real dot(const Vector &v) const {
    return x * v.x + y * v.y + z * v.z;
  }
  constexpr Vector cross(const Vector &v) const {
    return {y * v.z - z * v.y, z * v.x - x * v.z, x * v.y - y * v.x};
  }
  constexpr real lengthSquared() const { return dot(*this); }
  real length() const { return trax::sqrt(lengthSquared()); }
  Vector normalized() const { return *this * trax::rsqrt(lengthSquared()); }
};
constexpr Vector operator*(real s, const Vector &v) { return v * s; }
constexpr real dot(const Vector &a, const Vector &b) { return a.dot(b); }
constexpr Vector cross(const Vector &a, const Vector &b) { return a.cross(b); }
inline Vector normalize(const Vector &v) { return v.normalized(); }

struct Point {
  real x = 0, y = 0, z = 0;
  constexpr Point() = default;
  constexpr Point(real x, real y, real z) : x(x), y(y), z(z) {}

  constexpr Point operator+(const Vector &v) const {
    return {x + v.x, y + v.y, z + v.z};
  }
  constexpr Point operator-(const Vector &v) const {
    return {x - v.x, y - v.y, z - v.z};
  }
  constexpr Vector operator-(const Point &p) const {
    return {x - p.x, y - p.y, z - p.z};
  }
  constexpr Point &operator+=(const Vector &v) { return *this = *this + v; }
  // Adding two places means nothing; use a Vector for a displacement.
  Point operator+(const Point &) const = delete;
};

struct Color {
  real r = 0, g = 0, b = 0;
  constexpr Color() = default;
  constexpr Color(real r, real g, real b) : r(r), g(g), b(b) {}
  constexpr Color operator+(const Color &c) const {
    return {r + c.r, g + c.g, b + c.b};
  }
  constexpr Color operator*(const Color &c) const {
    return {r * c.r, g * c.g, b * c.b};
  }
  constexpr Color operator*(real s) const { return {r * s, g * s, b * s}; }
  constexpr Color &operator+=(const Color &c) { return *this = *this + c; }
  constexpr Color &operator*=(real s) { return *this = *this * s; }
};
constexpr Color operator*(real s, const Color &c) { return c * s; }

struct Ray {
  Point origin;
  Vector direction;
  constexpr Point at(real t) const { return origin + direction * t; }
};

struct Sphere {
  Point center;
  real radius = 1;
  Color color{1, 1, 1};

  // The nearest t in (tMin, tMax) where `ray` enters or leaves the sphere;
  // false if none.
  bool intersect(const Ray &ray, real tMin, real tMax, real &t) const {
    Vector oc = ray.origin - center;
    real a = ray.direction.lengthSquared();
    real halfB = oc.dot(ray.direction);
    real c = oc.lengthSquared() - radius * radius;
    real discriminant = halfB * halfB - a * c;
    if (discriminant < real(0))
      return false;
    real root = trax::sqrt(discriminant);
    real inverseA = real(1) / a;
    real near = (-halfB - root) * inverseA;
    if (near > tMin && near < tMax) {
      t = near;
      return true;
    }
    real far = (-halfB + root) * inverseA;
    if (far > tMin && far < tMax) {
      t = far;
      return true;
    }
    return false;
  }
  Vector normalAt(const Point &p) const {
    return (p - center) * (real(1) / radius);
  }
};

// A pinhole camera: pixel (u, v) in [0, 1]^2, v = 0 at the bottom (frame-buffer
// row 0).
class Camera {
public:
  constexpr Camera() = default;
  Camera(const Point &eye, const Point &target, const Vector &up,
         real verticalFovDegrees, real aspect)
      : eye_(eye) {
    Vector w = (eye - target).normalized();
    Vector u = up.cross(w).normalized();
    Vector v = w.cross(u);
    real halfHeight = trax::tan(verticalFovDegrees * (realPi / real(360)));
    real halfWidth = aspect * halfHeight;
    across_ = u * (real(2) * halfWidth);
    upSpan_ = v * (real(2) * halfHeight);
    lowerLeft_ = -w - u * halfWidth - v * halfHeight;
  }
  // The camera trax-sim loads from a .view file (START_CAMERA,
  // docs/memory-layout.md).
  static Camera fromGlobalMemory(int address) {
    Camera c;
    c.eye_ = Point(loadf(address, 0), loadf(address, 1), loadf(address, 2));
    Point corner(loadf(address, 3), loadf(address, 4), loadf(address, 5));
    c.lowerLeft_ = corner - c.eye_;
    c.across_ = Vector(loadf(address, 6), loadf(address, 7), loadf(address, 8));
    c.upSpan_ =
        Vector(loadf(address, 9), loadf(address, 10), loadf(address, 11));
    return c;
  }
  Ray ray(real u, real v) const {
    return {eye_, (lowerLeft_ + across_ * u + upSpan_ * v).normalized()};
  }
  constexpr const Point &eye() const { return eye_; }

private:
  Point eye_;
  Vector lowerLeft_; // from the eye to the image plane's lower-left corner
  Vector across_;
  Vector upSpan_;
};

// The frame buffer in global memory (START_FB): width x height pixels of 3
// floats.
class Image {
public:
  Image()
      : start_(GetFrameBufferAddress()), width_(loadi(0, TRAX_XRES)),
        height_(loadi(0, TRAX_YRES)) {}
  int width() const { return width_; }
  int height() const { return height_; }
  int pixels() const { return width_ * height_; }
  // Pixel (x, y), y = 0 at the bottom of the image.
  void set(int x, int y, const Color &c) const { setPixel(y * width_ + x, c); }
  void setPixel(int index, const Color &c) const {
    int a = start_ + 3 * index;
    // The frame buffer is float (a reference build rounds its doubles here).
    storef(static_cast<float>(c.r), a, 0);
    storef(static_cast<float>(c.g), a, 1);
    storef(static_cast<float>(c.b), a, 2);
  }

private:
  static int GetFrameBufferAddress() { return loadi(0, TRAX_START_FB); }
  int start_, width_, height_;
};

} // namespace trax
