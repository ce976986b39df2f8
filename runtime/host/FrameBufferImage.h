// Writes the frame buffer of a global-memory image to an image file, as
// trax-sim does.
#pragma once

#include "trax/MemoryImage.h"

#include <string>

namespace trax::host {
// Row 0 of the frame buffer is the bottom of the image; colours are clamped to
// [0, 1]. The format follows the file's extension (OpenImageIO). Throws
// std::runtime_error.
void writeFrameBuffer(const MemoryImage &image, const std::string &path);
} // namespace trax::host
