// Reads a Wavefront OBJ model with its MTL materials and map_K* textures.
#pragma once

#include "trax/scene/Model.h"

#include <filesystem>

namespace trax::scene {

struct ObjLoadOptions {
  bool loadTextures = true; // read map_Ka/map_Kd/map_Ks images (OpenImageIO)
};

// Throws SceneError naming the file and line of the first problem: unknown
// keyword, bad or non-finite number, face index out of range, missing .mtl or
// texture file, ... Semantics follow simtrax: a face before any `usemtl` gets
// material 0, a `usemtl` naming no known material gets the default grey
// material (index materials.size()), polygons are split into fans (0, i, i+1)
// so that quads become (0 1 2), (0 2 3).
Model loadObj(const std::filesystem::path &file,
              const ObjLoadOptions &options = {});

} // namespace trax::scene
