#include "trax/scene/ObjLoader.h"

#include "ObjText.h"
#include "TextureLoader.h"
#include "trax/scene/SceneError.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <fstream>
#include <map>

namespace trax::scene {
namespace {

namespace fs = std::filesystem;

// Finds or loads the texture `name` (as spelled in `mtl`), sharing identical
// names.
int32_t textureIndex(Model &model, const fs::path &mtl, const std::string &name,
                     const ObjLoadOptions &options) {
  if (name.empty() || !options.loadTextures)
    return -1;
  for (size_t i = 0; i < model.textures.size(); ++i)
    if (model.textures[i].name == name)
      return static_cast<int32_t>(i);
  std::string path = name;
  std::replace(path.begin(), path.end(), '\\', '/');
  fs::path file =
      fs::path(path).is_absolute() ? fs::path(path) : mtl.parent_path() / path;
  model.textures.push_back(detail::loadTexture(file));
  model.textures.back().name = name;
  return static_cast<int32_t>(model.textures.size() - 1);
}

TextureMap textureMap(Model &model, const fs::path &mtl,
                      const std::string &name,
                      const tinyobj::texture_option_t &option,
                      const ObjLoadOptions &options) {
  TextureMap map;
  map.texture = textureIndex(model, mtl, name, options);
  if (map.texture >= 0) {
    map.scaleU = option.scale[0];
    map.scaleV = option.scale[1];
    map.offsetU = option.origin_offset[0];
    map.offsetV = option.origin_offset[1];
  }
  return map;
}

void loadMaterials(Model &model, const fs::path &mtl,
                   const ObjLoadOptions &options) {
  std::ifstream in(mtl);
  if (!in)
    throw SceneError(mtl, 0, "cannot open file");
  std::map<std::string, int> names;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  tinyobj::LoadMtl(&names, &materials, &in, &warning, &error);
  if (!error.empty())
    throw SceneError(mtl, 0, error);
  for (const tinyobj::material_t &m : materials) {
    Material material;
    material.name = m.name;
    material.illum = m.illum;
    material.ka = {m.ambient[0], m.ambient[1], m.ambient[2]};
    material.kd = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
    material.ks = {m.specular[0], m.specular[1], m.specular[2]};
    material.maps[0] =
        textureMap(model, mtl, m.ambient_texname, m.ambient_texopt, options);
    material.maps[1] =
        textureMap(model, mtl, m.diffuse_texname, m.diffuse_texopt, options);
    material.maps[2] =
        textureMap(model, mtl, m.specular_texname, m.specular_texopt, options);
    model.materials.push_back(std::move(material));
  }
}

} // namespace

Model loadObj(const fs::path &file, const ObjLoadOptions &options) {
  detail::ObjText obj = detail::parseObj(file);
  Model model;
  for (const fs::path &mtl : obj.mtlFiles)
    loadMaterials(model, mtl, options);
  if (model.materials.size() != obj.materialNames.size())
    throw SceneError(file, 0,
                     "tinyobjloader read " +
                         std::to_string(model.materials.size()) +
                         " materials where the .mtl files name " +
                         std::to_string(obj.materialNames.size()));
  if (obj.faces.empty())
    throw SceneError(file, 0, "the model has no faces");

  size_t triangles = 0;
  for (const detail::ObjFace &face : obj.faces)
    triangles += face.corners - 2;
  model.triangles.reserve(triangles);
  auto corner = [&](const detail::ObjFace &face, uint32_t i, Triangle &tri,
                    int slot) {
    const detail::ObjCorner &c = obj.corners[face.firstCorner + i];
    tri.positions[slot] = obj.positions[c.position];
    if (c.texCoord >= 0) {
      tri.texCoords[slot] = obj.texCoords[c.texCoord];
      model.hasTexCoords = true;
    }
    if (c.normal >= 0) {
      tri.normals[slot] = obj.normals[c.normal];
      model.hasNormals = true;
    }
  };
  for (const detail::ObjFace &face : obj.faces)
    for (uint32_t i = 1; i + 1 < face.corners; ++i) {
      Triangle tri;
      corner(face, 0, tri, 0);
      corner(face, i, tri, 1);
      corner(face, i + 1, tri, 2);
      tri.material = face.material;
      model.triangles.push_back(tri);
    }
  return model;
}

} // namespace trax::scene
