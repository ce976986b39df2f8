// Writes the frame buffer (W x H x 3 floats, row 0 at the bottom) as an image
// file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace trax::simtool {

// Float formats (.exr, .hdr) get the values as they are; the others get 8 bits
// per channel from the values clamped to [0, 1] (simtrax wrapped values above 1
// around), NaN as 0. Throws std::runtime_error naming the file on failure.
void writeImage(const std::string &path, uint32_t width, uint32_t height,
                const std::vector<float> &rgbBottomUp);

// The 8-bit value of one channel.
uint8_t toByte(float v);

} // namespace trax::simtool
