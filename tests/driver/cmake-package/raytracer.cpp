// The smallest ray tracer a student might start from: one sphere, shaded by its normal.
#include "trax.hpp"

void trax_main() {
  trax::Image image;
  trax::Sphere sphere{trax::Point(0, 0, -3), 1.0f};
  trax::Camera camera(trax::Point(0, 0, 0), trax::Point(0, 0, -1), trax::Vector(0, 1, 0), 60.0f,
                      1.0f);
  for (int pixel = atomicinc(0); pixel < image.pixels(); pixel = atomicinc(0)) {
    int x = pixel % image.width(), y = pixel / image.width();
    trax::Ray ray = camera.ray((x + 0.5f) / image.width(), (y + 0.5f) / image.height());
    float t;
    trax::Color c(0.1f, 0.1f, 0.1f);
    if (sphere.intersect(ray, 0.0f, 100.0f, t)) {
      trax::Vector n = sphere.normalAt(ray.at(t));
      c = trax::Color(0.5f + 0.5f * n.x, 0.5f + 0.5f * n.y, 0.5f + 0.5f * n.z);
    }
    image.set(x, y, c);
  }
  if (GetThreadID() == 0)
    printf("raytracer done\n");
}
