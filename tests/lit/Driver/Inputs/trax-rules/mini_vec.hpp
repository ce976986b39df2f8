// A stand-in for GLM in the position the real one has (a system header,
// included through -isystem) for the double-type tests: a vector class
// template with double typedefs, function templates, records holding doubles
// directly, through arrays and bases, and double values and functions.
#pragma once

namespace mini {

template <class T> struct tvec3 {
  T x, y, z;
  tvec3() = default;
  constexpr explicit tvec3(T s) : x(s), y(s), z(s) {}
  constexpr tvec3(T a, T b, T c) : x(a), y(b), z(c) {}
};
using vec3 = tvec3<float>;
using dvec3 = tvec3<double>;

template <class T> T dot(const tvec3<T> &a, const tvec3<T> &b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T> tvec3<T> operator*(const tvec3<T> &a, T s) {
  return tvec3<T>(a.x * s, a.y * s, a.z * s);
}
template <class T> T length(const tvec3<T> &a) { return dot(a, a); }

struct Sample { // a record holding a double
  double weight;
  float value;
};
struct Samples { // through an array
  Sample all[2];
};
struct Weighted : Sample {}; // through a base
template <class T> struct Box {
  T value;
};

inline constexpr double pi = 3.14159265358979323846;
dvec3 origin();
inline dvec3 unitX() { return dvec3(1.0, 0.0, 0.0); }
inline float dotOfUnits() { return (float)dot(unitX(), unitX()); }

} // namespace mini
