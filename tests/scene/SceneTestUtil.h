// Helpers shared by the scene tests: temporary files, reading words back from
// an image.
#pragma once

#include "trax/MemoryImage.h"

#include <glm/vec3.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace trax::scene::testing {

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("trax-scene-test-" + std::to_string(::getpid()) + "-" +
             std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::filesystem::path write(const std::string &name,
                              const std::string &text) const {
    std::filesystem::path file = path_ / name;
    std::ofstream(file) << text;
    return file;
  }
  const std::filesystem::path &path() const { return path_; }

private:
  std::filesystem::path path_;
};

inline glm::vec3 vec3At(const MemoryImage &image, uint32_t address) {
  return {image.getFloat(address), image.getFloat(address + 1),
          image.getFloat(address + 2)};
}

inline int32_t intAt(const MemoryImage &image, uint32_t address) {
  return static_cast<int32_t>(image.get(address));
}

} // namespace trax::scene::testing
