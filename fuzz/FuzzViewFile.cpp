// The scene library's .view reader and the camera words it derives from a view.
#include "TempFiles.h"
#include "trax/scene/SceneError.h"
#include "trax/scene/ViewFile.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  auto path = trax::fuzz::writeScratchFile(
      "fuzz.view", std::string_view(reinterpret_cast<const char *>(data), size));
  try {
    trax::scene::View view = trax::scene::readViewFile(path);
    (void)trax::scene::cameraWords(view, 1000.0f);
  } catch (const trax::scene::SceneError &) {
  }
  return 0;
}
