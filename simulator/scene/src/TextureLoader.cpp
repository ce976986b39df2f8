#include "TextureLoader.h"

#include "trax/scene/SceneError.h"

#include <OpenImageIO/imageio.h>

namespace trax::scene::detail {

Texture loadTexture(const std::filesystem::path &file) {
  auto input = OIIO::ImageInput::open(file.string());
  if (!input)
    throw SceneError(file, 0, "cannot read texture: " + OIIO::geterror());
  const OIIO::ImageSpec &spec = input->spec();
  Texture texture;
  texture.width = spec.width;
  texture.height = spec.height;
  texture.channels = spec.nchannels;
  if (texture.channels == 2 || texture.channels > 4 || texture.channels < 1)
    throw SceneError(file, 0,
                     "unsupported texture with " +
                         std::to_string(texture.channels) +
                         " channels (1, 3 or 4 are supported)");
  size_t rowBytes = static_cast<size_t>(texture.width) * texture.channels;
  std::vector<uint8_t> topDown(rowBytes * texture.height);
  if (!input->read_image(0, 0, 0, texture.channels, OIIO::TypeDesc::UINT8,
                         topDown.data()))
    throw SceneError(file, 0, "cannot read texture: " + input->geterror());
  texture.texels.resize(topDown.size());
  for (int y = 0; y < texture.height; ++y)
    std::copy_n(topDown.data() + (texture.height - 1 - y) * rowBytes, rowBytes,
                texture.texels.data() + y * rowBytes);
  return texture;
}

} // namespace trax::scene::detail
