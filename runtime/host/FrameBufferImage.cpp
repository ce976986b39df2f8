#include "FrameBufferImage.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace trax::host {

void writeFrameBuffer(const MemoryImage &image, const std::string &path) {
  int width = static_cast<int>(image.slot(TRAX_XRES));
  int height = static_cast<int>(image.slot(TRAX_YRES));
  uint32_t fb = image.slot(TRAX_START_FB);
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) {
        float v = image.getFloat(
            fb + 3u * (static_cast<uint32_t>(y) * width + x) + c);
        v = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
        size_t row =
            static_cast<size_t>(height - 1 - y); // flip: row 0 is the bottom
        pixels[(row * width + x) * 3 + c] =
            static_cast<unsigned char>(std::lround(v * 255.0f));
      }
    }
  }
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
    throw std::runtime_error("cannot write '" + path +
                             "': " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec) ||
      !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !out->close())
    throw std::runtime_error("cannot write '" + path + "': " + out->geterror());
}

} // namespace trax::host
