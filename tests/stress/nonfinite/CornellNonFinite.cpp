// The cornell sample's shading path (samples/cornell/cornell.cpp, included
// with its entry point renamed) fed inputs that make NaN and infinity:
// nonfinite_cornell.py runs it on the Cornell box plus degenerate triangles
// (zero area, collinear, a sliver whose normal underflows, a needle one ulp
// wide, one whose edges overflow), lit from points on surfaces and vertices,
// through the sample's axis-aligned camera. Every thread shades camera rays
// (9 per pixel) and rays aimed along the axes at the degenerate triangles and
// checks each colour before the frame-buffer clamp (which would turn a NaN into
// 1: fmin is minNum); then the sample renders and thread 0 checks every
// frame-buffer word. Prints the counts.
#define trax_main cornellMain
#include "../../../samples/cornell/cornell.cpp"
#undef trax_main

namespace {

bool finite(float x) { return x - x == 0.0f; } // NaN - NaN, inf - inf: NaN
bool good(const Color &c) {
  return finite(c.r) && finite(c.g) && finite(c.b) && c.r >= 0.0f &&
         c.g >= 0.0f && c.b >= 0.0f;
}

struct Probe {
  float ox, oy, oz, dx, dy, dz;
};
// Axis rays at the degenerate triangles (nonfinite_cornell.py) and the box.
constexpr Probe probes[] = {
    {1.5e-20f, 1.2e-20f, -800.0f, 0, 0, 1}, // the sliver
    {300, 300, -800, 0, 0, 1},              // the zero-area point
    {150, 150, -800, 0, 0, 1},              // the collinear triangle
    {250, 100.000005f, -800, 0, 0, 1},      // the needle
    {0, 0, -800, 0, 0, 1},                  // the box's corner edge
    {278, 273, 0, 0, -1, 0},                // straight down
    {278, 273, 279.5f, 1, 0, 0},            // at the red wall
    {0, 0, 0, 1, 1, 1},                     // from a corner vertex
    {0, 273, 0, 0, -1, 0},     // at the floor's vertex (0, 0, 0), exactly
    {150, 273, 400, 0, -1, 0}, // at the floor, where one light sits
};
constexpr int probeCount = sizeof(probes) / sizeof(probes[0]);
constexpr int raysPerPixel = 9;

} // namespace

extern "C" void trax_main() {
  trax::Image image;
  trax::Camera camera = trax::Camera::fromGlobalMemory(GetCamera());
  trax::rt::Bvh bvh(GetBVH());
  float invWidth = GetInvXRes(), invHeight = GetInvYRes();
  int items = image.pixels() * raysPerPixel + probeCount;
  int bad = 0;
  for (int k = atomicinc(1); k < items; k = atomicinc(1)) {
    Ray ray;
    if (k < probeCount) {
      const Probe &p = probes[k];
      ray = Ray{Point(p.ox, p.oy, p.oz), Vector(p.dx, p.dy, p.dz)};
    } else {
      int pixel = (k - probeCount) / raysPerPixel;
      int sub = (k - probeCount) % raysPerPixel;
      int x = pixel % image.width(), y = pixel / image.width();
      ray = camera.ray((x + (sub % 3 + 0.5f) / 3.0f) * invWidth,
                       (y + (sub / 3 + 0.5f) / 3.0f) * invHeight);
    }
    Color c = shade(bvh, ray);
    if (!good(c))
      ++bad;
  }
  atomicadd(2, bad);
  barrier(3);
  cornellMain();
  barrier(4);
  if (GetThreadID() != 0)
    return;
  int fb = GetFrameBuffer(), badWords = 0;
  for (int w = 0; w < 3 * image.pixels(); ++w) {
    float v = loadf(fb, w);
    if (!(finite(v) && v >= 0.0f && v <= 1.0f))
      ++badWords;
  }
  printf("shaded %d rays: %d non-finite or negative colours\n", items,
         global_reg_read(2));
  printf("frame buffer: %d words, %d non-finite or outside [0, 1]\n",
         3 * image.pixels(), badWords);
}
