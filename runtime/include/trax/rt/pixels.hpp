// The frame buffer's pixels shared out among the threads, and the camera's
// rays through them: the outer loop of every sample that renders an image.
// Threads take the next free pixel from global register 0 (atomicinc, as in
// simtrax's samples), so a thread that finishes early takes more and the load
// balances itself whatever a pixel costs.
#pragma once

#include "trax/geometry.hpp"
#include "trax/slots.h"

namespace trax::rt {

// Column x and row y (0 at the bottom) of the frame buffer; index is
// y * width + x, the pixel's number in the order threads take them.
struct Pixel {
  int x, y, index;
};

// Calls shade(pixel) for every pixel this thread takes, until none is left.
template <class Shade>
TRAX_ALWAYS_INLINE void forEachPixel(const Image &image, Shade &&shade) {
  for (int index = atomicinc(0); index < image.pixels(); index = atomicinc(0))
    shade(Pixel{index % image.width(), index / image.width(), index});
}

// A camera's rays through points of the image's pixels, from the inverse
// resolution in the global-memory header (INV_XRES, INV_YRES).
class PixelCamera {
public:
  explicit PixelCamera(const Camera &camera)
      : camera_(camera), invWidth_(loadf(0, TRAX_INV_XRES)),
        invHeight_(loadf(0, TRAX_INV_YRES)) {}
  // The ray through (x + dx, y + dy) in pixel units: the pixel's centre by
  // default, a jittered point for sampling with dx, dy in [0, 1).
  Ray ray(const Pixel &pixel, real dx = real(0.5f),
          real dy = real(0.5f)) const {
    return camera_.ray((static_cast<real>(pixel.x) + dx) * invWidth_,
                       (static_cast<real>(pixel.y) + dy) * invHeight_);
  }

private:
  Camera camera_;
  real invWidth_, invHeight_;
};

} // namespace trax::rt
