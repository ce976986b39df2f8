// simtrax's .view camera file and the 34-word camera it puts in global memory.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <filesystem>

namespace trax::scene {

// The 15 numbers of a .view file, in file order.
struct View {
  glm::vec3 eye{0.0f}, gaze{0.0f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f};
  float aperture = 0, left = -1, right = 1, bottom = -1, top = 1, distance = 1;
};

// Throws SceneError (file and line) unless the file holds exactly 15 finite
// numbers with a non-zero gaze and up, up not parallel to gaze, left != right,
// bottom != top, distance != 0.
View readViewFile(const std::filesystem::path &file);

inline constexpr int kCameraWords = 34;

// eye, lower-left corner, across, up, unit gaze, u, v, unit u, unit v (3 words
// each), then aperture, left, right, bottom, top, near (= distance), far.
// Computed as simtrax does, in double precision from the file's floats, so the
// words match simtrax's bit for bit.
std::array<float, kCameraWords> cameraWords(const View &view, float far);

// The light file: one point light, "x y z".
glm::vec3 readLightFile(const std::filesystem::path &file);

} // namespace trax::scene
