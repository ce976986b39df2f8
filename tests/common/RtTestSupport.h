// What the host tests of the runtime's ray-tracing headers (tests/rt,
// tests/stress) share: the geometry's names, float infinity, random unit
// directions, a scratch directory for the OBJ files they write, and a scene
// loaded by the scene library into simtrax's global-memory layout (with its
// BVH), as trax-sim would, so the tests run the headers on it. Linking
// trax_rt_test_support compiles a test like trax-sim rounds (TRAX_HOST, no FMA
// contraction).
#pragma once

#include "trax/intersect.hpp"
#include "trax/scene/SceneMemory.h"
#include "trax/slots.h"

#include <unistd.h>

#include <filesystem>
#include <limits>
#include <random>
#include <string>

namespace trax::test {

using trax::Point;
using trax::Ray;
using trax::Vector;
namespace rt = trax::rt;

inline constexpr float inf = std::numeric_limits<float>::infinity();

// A direction uniform on the unit sphere (normalised Gaussian deviates).
inline Vector unitVector(std::mt19937 &rng) {
  std::normal_distribution<float> g;
  for (;;) {
    Vector v(g(rng), g(rng), g(rng));
    if (v.lengthSquared() > 1e-6f)
      return v.normalized();
  }
}

// A fresh directory in the system's temporary one, removed with its contents
// at the end of the scope; the process id keeps concurrent test runs apart.
class ScratchDirectory {
public:
  explicit ScratchDirectory(const std::string &prefix)
      : path_(std::filesystem::temp_directory_path() /
              (prefix + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ScratchDirectory(const ScratchDirectory &) = delete;
  ScratchDirectory &operator=(const ScratchDirectory &) = delete;
  ~ScratchDirectory() { std::filesystem::remove_all(path_); }
  std::filesystem::path operator/(const std::string &name) const {
    return path_ / name;
  }

private:
  std::filesystem::path path_;
};

// The model's global memory, which the headers' loads read while this lives.
class LoadedScene {
public:
  explicit LoadedScene(const std::filesystem::path &model) {
    trax::scene::SceneOptions options;
    options.model = model;
    trax::scene::buildSceneMemory(options, image_);
    trax::host::memory = image_.words().data();
    trax::host::memoryWords = image_.size();
  }
  LoadedScene(const LoadedScene &) = delete;
  LoadedScene &operator=(const LoadedScene &) = delete;
  ~LoadedScene() {
    trax::host::memory = nullptr;
    trax::host::memoryWords = 0;
  }
  int root() const { return static_cast<int>(image_.slot(TRAX_START_SCENE)); }
  int triangles() const {
    return static_cast<int>(image_.slot(TRAX_START_TRIANGLES));
  }
  int triangleCount() const {
    return static_cast<int>(image_.slot(TRAX_NUM_TRIANGLES));
  }

private:
  trax::MemoryImage image_;
};

} // namespace trax::test
