// The Mandelbrot set: iterate z = z^2 + c per pixel and colour by the escape
// count.
#include "trax.hpp"
#include "trax/rt/pixels.hpp"

namespace {

constexpr int maxIterations = 256;

int escapeCount(float cx, float cy) {
  float x = 0.0f, y = 0.0f;
  int n = 0;
  while (n < maxIterations && x * x + y * y <= 4.0f) {
    float xNew = x * x - y * y + cx;
    y = 2.0f * x * y + cy;
    x = xNew;
    ++n;
  }
  return n;
}

trax::Color palette(int n) {
  if (n == maxIterations)
    return trax::Color(0.0f, 0.0f, 0.0f);
  float t = static_cast<float>(n) / maxIterations;
  return trax::Color(9.0f * (1 - t) * t * t * t,
                     15.0f * (1 - t) * (1 - t) * t * t,
                     8.5f * (1 - t) * (1 - t) * (1 - t) * t);
}

} // namespace

void trax_main() {
  trax::Image image;
  float invWidth = GetInvXRes(), invHeight = GetInvYRes();
  trax::rt::forEachPixel(image, [&](const trax::rt::Pixel &pixel) {
    // The view: real part in [-2.2, 0.8], imaginary part in [-1.2, 1.2].
    float cx = -2.2f + 3.0f * (pixel.x + 0.5f) * invWidth;
    float cy = -1.2f + 2.4f * (pixel.y + 0.5f) * invHeight;
    image.set(pixel.x, pixel.y, palette(escapeCount(cx, cy)));
  });
}
