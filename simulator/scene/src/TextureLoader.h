// Reads an image file (any format OpenImageIO knows) into simtrax's texture
// layout.
#pragma once

#include "trax/scene/Model.h"

#include <filesystem>

namespace trax::scene::detail {

// 8-bit channels, rows bottom to top (simtrax read textures as TGA from
// ImageMagick). Throws SceneError for unreadable files and for 2 or more than 4
// channels.
Texture loadTexture(const std::filesystem::path &file);

} // namespace trax::scene::detail
