// The line-by-line reading of OBJ and MTL text. OBJ geometry is parsed here
// rather than by tinyobjloader because tinyobjloader 2.0rc10 drops the third
// texture coordinate (which simtrax stores) and accepts bad input silently;
// every problem is reported with its file and line: unknown keywords, malformed
// or non-finite numbers, out-of-range face indices, missing files. MTL files
// are checked here and then parsed by tinyobjloader.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace trax::scene::detail {

struct MtlSummary {
  std::vector<std::string> materialNames; // newmtl, in order
  std::vector<std::filesystem::path>
      textureFiles; // map_Ka/map_Kd/map_Ks files referenced
};

// One corner of a face: 0-based indices, -1 where the face gives none.
struct ObjCorner {
  int32_t position = -1, texCoord = -1, normal = -1;
};

struct ObjFace {
  uint32_t firstCorner = 0, corners = 0;
  int32_t material =
      0; // simtrax's index; -1 until resolved to the grey default
};

struct ObjText {
  std::vector<std::filesystem::path> mtlFiles; // in mtllib order
  std::vector<std::string> materialNames;      // all materials, in mtllib order
  std::vector<glm::vec3> positions, texCoords, normals;
  std::vector<ObjCorner> corners;
  std::vector<ObjFace> faces; // in file order
};

MtlSummary validateMtl(const std::filesystem::path &file);
ObjText parseObj(const std::filesystem::path &file);

} // namespace trax::scene::detail
