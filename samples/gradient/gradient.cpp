// A colour gradient: red grows to the right, green to the top. Pixels are handed out with
// atomicinc on global register 0, so every thread takes the next free pixel.
#include "trax.hpp"

void trax_main() {
  trax::Image image;
  float invWidth = GetInvXRes(), invHeight = GetInvYRes();
  for (int pixel = atomicinc(0); pixel < image.pixels(); pixel = atomicinc(0)) {
    int x = pixel % image.width(), y = pixel / image.width();
    image.set(x, y, trax::Color((x + 0.5f) * invWidth, (y + 0.5f) * invHeight, 0.25f));
  }
}
