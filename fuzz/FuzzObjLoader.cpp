// The scene library's OBJ/MTL reader, then the BVH build over what it accepted. One input
// holds both files: the OBJ text, optionally followed by a line "#--mtl--" and the text of
// fuzz.mtl (which the OBJ part names with `mtllib fuzz.mtl`). Textures are not read: their
// decoding is OpenImageIO's, and their names could point anywhere on the host.
#include "TempFiles.h"
#include "trax/scene/Bvh.h"
#include "trax/scene/ObjLoader.h"
#include "trax/scene/SceneError.h"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

using namespace trax;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  std::string_view input(reinterpret_cast<const char *>(data), size);
  constexpr std::string_view separator = "\n#--mtl--\n";
  std::string_view obj = input, mtl;
  if (size_t at = input.find(separator); at != std::string_view::npos) {
    obj = input.substr(0, at);
    mtl = input.substr(at + separator.size());
  }
  fuzz::writeScratchFile("fuzz.mtl", mtl);
  auto path = fuzz::writeScratchFile("fuzz.obj", obj);
  scene::Model model;
  try {
    model = scene::loadObj(path, {.loadTextures = false});
  } catch (const scene::SceneError &) {
    return 0;
  }
  std::vector<scene::Aabb> bounds(model.triangles.size());
  for (size_t k = 0; k < bounds.size(); ++k)
    for (const auto &p : model.triangles[k].positions)
      bounds[k].extend(p);
  (void)scene::buildBvh(bounds);
  return 0;
}
