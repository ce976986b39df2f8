// The one error type the scene library throws: what went wrong and where (file,
// line).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace trax::scene {

class SceneError : public std::runtime_error {
public:
  // `line` 0 means the message is about the file as a whole (missing,
  // unreadable...).
  SceneError(const std::filesystem::path &file, int line,
             const std::string &what)
      : std::runtime_error(format(file, line, what)) {}
  explicit SceneError(const std::string &what) : std::runtime_error(what) {}

private:
  static std::string format(const std::filesystem::path &file, int line,
                            const std::string &what) {
    std::string where = file.string();
    if (line > 0)
      where += ":" + std::to_string(line);
    return where + ": " + what;
  }
};

} // namespace trax::scene
