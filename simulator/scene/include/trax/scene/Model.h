// A triangle model as loaded from OBJ/MTL, before it is laid out in global
// memory.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace trax::scene {

struct Triangle {
  std::array<glm::vec3, 3> positions;
  std::array<glm::vec3, 3> texCoords{}; // zero where the face gives none
  std::array<glm::vec3, 3> normals{};   // zero where the face gives none
  int32_t material = 0;                 // index into Model::materials
};

// An image as simtrax stores it: rows bottom to top, 8-bit channels.
struct Texture {
  std::string
      name; // as spelled in the .mtl file; identical names share one copy
  int32_t width = 0, height = 0, channels = 0;
  std::vector<uint8_t> texels; // height * width * channels, row 0 = bottom
};

struct TextureMap {
  int32_t texture = -1; // index into Model::textures, -1 = none
  float scaleU = 0, scaleV = 0, offsetU = 0, offsetV = 0;
};

struct Material {
  std::string name;
  int32_t illum = 0;
  glm::vec3 ka{0.0f}, kd{0.0f}, ks{0.0f};
  std::array<TextureMap, 3> maps; // Ka, Kd, Ks
};

struct Model {
  std::vector<Triangle> triangles;
  std::vector<Material>
      materials; // from the .mtl files, in order; no default material
  std::vector<Texture> textures;
  bool hasTexCoords = false, hasNormals = false;
};

} // namespace trax::scene
