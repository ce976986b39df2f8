#include "ImageOutput.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <stdexcept>

namespace trax::simtool {

uint8_t toByte(float v) {
  if (!(v > 0.0f)) // NaN and negatives
    return 0;
  return static_cast<uint8_t>(std::min(v, 1.0f) * 255.0f + 0.5f);
}

void writeImage(const std::string &path, uint32_t width, uint32_t height,
                const std::vector<float> &rgb) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos
                                    ? path.size()
                                    : path.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  bool floats = ext == "exr" || ext == "hdr" || ext == "pfm";
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
    throw std::runtime_error(path + ": cannot write this image format (" +
                             OIIO::geterror() + ")");
  OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height), 3,
                       floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec))
    throw std::runtime_error(path + ": " + out->geterror());
  bool ok;
  size_t rowValues = size_t(width) * 3;
  if (floats) {
    std::vector<float> flipped(rgb.size());
    for (uint32_t y = 0; y < height; ++y)
      std::copy_n(rgb.begin() + (height - 1 - y) * rowValues, rowValues,
                  flipped.begin() + y * rowValues);
    ok = out->write_image(OIIO::TypeDesc::FLOAT, flipped.data());
  } else {
    std::vector<uint8_t> bytes(rgb.size());
    for (uint32_t y = 0; y < height; ++y)
      for (size_t k = 0; k < rowValues; ++k)
        bytes[y * rowValues + k] =
            toByte(rgb[(height - 1 - y) * rowValues + k]);
    ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  }
  if (!ok || !out->close())
    throw std::runtime_error(path + ": " + out->geterror());
}

} // namespace trax::simtool
