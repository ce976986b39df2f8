// Path-based readers (OBJ/MTL, .view, .light) are fuzzed through real files: one private
// directory per fuzzing process, rewritten for every input.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

namespace trax::fuzz {

inline const std::filesystem::path &scratchDirectory() {
  static const std::filesystem::path dir = [] {
    const char *base = std::getenv("TMPDIR");
    std::filesystem::path d = std::filesystem::path(base && *base ? base : "/tmp") /
                              ("trax-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  static const bool cleanUp = [] {
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratchDirectory(), ignored);
    });
    return true;
  }();
  (void)cleanUp;
  return dir;
}

// Writes `bytes` to `name` in the scratch directory and returns its path.
inline std::filesystem::path writeScratchFile(const std::string &name, std::string_view bytes) {
  std::filesystem::path p = scratchDirectory() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

} // namespace trax::fuzz
