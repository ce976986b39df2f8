// The scene library's .light reader (one point light, "x y z").
#include "TempFiles.h"
#include "trax/scene/SceneError.h"
#include "trax/scene/ViewFile.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  auto path = trax::fuzz::writeScratchFile(
      "fuzz.light", std::string_view(reinterpret_cast<const char *>(data), size));
  try {
    (void)trax::scene::readLightFile(path);
  } catch (const trax::scene::SceneError &) {
  }
  return 0;
}
