// A colour gradient: red grows to the right, green to the top. Pixels are
// handed out with atomicinc on global register 0 (trax::rt::forEachPixel), so
// every thread takes the next free pixel.
#include "trax.hpp"
#include "trax/rt/pixels.hpp"

void trax_main() {
  trax::Image image;
  float invWidth = GetInvXRes(), invHeight = GetInvYRes();
  trax::rt::forEachPixel(image, [&](const trax::rt::Pixel &pixel) {
    image.set(pixel.x, pixel.y,
              trax::Color((pixel.x + 0.5f) * invWidth,
                          (pixel.y + 0.5f) * invHeight, 0.25f));
  });
}
