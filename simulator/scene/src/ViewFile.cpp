#include "trax/scene/ViewFile.h"

#include "trax/scene/SceneError.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace trax::scene {
namespace {

namespace fs = std::filesystem;

// Reads exactly `count` whitespace-separated finite numbers from `file`.
std::vector<float> readNumbers(const fs::path &file, size_t count) {
  std::ifstream in(file);
  std::error_code error; // a name too long for the file system: cannot open, not an exception
  if (fs::is_directory(file, error) || !in)
    throw SceneError(file, 0, "cannot open file");
  std::vector<float> numbers;
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    if (auto hash = line.find('#'); hash != std::string::npos)
      line.resize(hash);
    std::istringstream tokens(line);
    for (std::string token; tokens >> token;) {
      char *end = nullptr;
      float value = std::strtof(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0')
        throw SceneError(file, lineNumber, "'" + token + "' is not a number");
      if (!std::isfinite(value))
        throw SceneError(file, lineNumber,
                         "'" + token + "' is not a finite number");
      if (numbers.size() == count)
        throw SceneError(file, lineNumber,
                         "more than the " + std::to_string(count) +
                             " numbers expected");
      numbers.push_back(value);
    }
  }
  if (numbers.size() != count)
    throw SceneError(file, lineNumber,
                     "expected " + std::to_string(count) + " numbers, found " +
                         std::to_string(numbers.size()));
  return numbers;
}

// simtrax's Vector3 arithmetic: doubles, unit vectors through 1 / sqrt.
struct D3 {
  double x, y, z;
};
D3 toD3(glm::vec3 v) { return {v.x, v.y, v.z}; }
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator*(double s, D3 a) { return {s * a.x, s * a.y, s * a.z}; }
D3 operator/(D3 a, double s) { return {a.x / s, a.y / s, a.z / s}; }
D3 cross(D3 a, D3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
D3 unit(D3 v) {
  double k = 1.0 / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x * k, v.y * k, v.z * k};
}

} // namespace

View readViewFile(const fs::path &file) {
  std::vector<float> n = readNumbers(file, 15);
  View view;
  view.eye = {n[0], n[1], n[2]};
  view.gaze = {n[3], n[4], n[5]};
  view.up = {n[6], n[7], n[8]};
  view.aperture = n[9];
  view.left = n[10];
  view.right = n[11];
  view.bottom = n[12];
  view.top = n[13];
  view.distance = n[14];
  auto length2 = [](glm::vec3 v) { return v.x * v.x + v.y * v.y + v.z * v.z; };
  if (length2(view.gaze) == 0)
    throw SceneError(file, 0, "the gaze direction (numbers 4-6) is zero");
  if (length2(view.up) == 0)
    throw SceneError(file, 0, "the up vector (numbers 7-9) is zero");
  D3 side = cross(toD3(view.up), toD3(view.gaze));
  if (side.x * side.x + side.y * side.y + side.z * side.z == 0)
    throw SceneError(file, 0,
                     "the up vector is parallel to the gaze direction");
  if (view.left == view.right || view.bottom == view.top)
    throw SceneError(file, 0,
                     "the image plane window (left right bottom top) is empty");
  if (view.distance == 0)
    throw SceneError(file, 0,
                     "the distance to the image plane (number 15) is zero");
  return view;
}

std::array<float, kCameraWords> cameraWords(const View &view, float far) {
  D3 gaze = toD3(view.gaze);
  D3 unitGaze = unit(gaze);
  D3 w = unit(D3{-gaze.x, -gaze.y, -gaze.z});
  D3 u = unit(cross(unit(toD3(view.up)), w));
  D3 v = unit(cross(w, u));
  double distance = view.distance;
  D3 corner = toD3(view.eye) + double(view.left) * u + double(view.bottom) * v +
              distance * unitGaze;
  D3 uScaled = u / distance;
  float aspect =
      (view.right - view.left) / (view.top - view.bottom); // float, as simtrax
  D3 vScaled = unit(cross(uScaled, gaze)) / distance / double(aspect);
  D3 across = double(view.right - view.left) * u;
  D3 up = double(view.top - view.bottom) * v;

  std::array<float, kCameraWords> words{};
  int at = 0;
  auto put = [&](D3 d) {
    words[at++] = static_cast<float>(d.x);
    words[at++] = static_cast<float>(d.y);
    words[at++] = static_cast<float>(d.z);
  };
  put(toD3(view.eye));
  put(corner);
  put(across);
  put(up);
  put(unitGaze);
  put(uScaled);
  put(vScaled);
  put(unit(uScaled));
  put(unit(vScaled));
  for (float f : {view.aperture, view.left, view.right, view.bottom, view.top,
                  view.distance, far})
    words[at++] = f;
  return words;
}

glm::vec3 readLightFile(const fs::path &file) {
  std::vector<float> n = readNumbers(file, 3);
  return {n[0], n[1], n[2]};
}

} // namespace trax::scene
