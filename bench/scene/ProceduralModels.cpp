#include "ProceduralModels.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

namespace trax::scene::bench {

std::vector<TrianglePoints> tessellatedSphere(int rings, int segments) {
  auto point = [&](int ring, int segment) {
    double theta = std::numbers::pi * ring / rings,
           phi = 2 * std::numbers::pi * segment / segments;
    return glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                     std::sin(theta) * std::sin(phi));
  };
  std::vector<TrianglePoints> tris;
  tris.reserve(size_t(2) * rings * segments);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      glm::vec3 a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1),
                d = point(r, s + 1);
      if (r > 0)
        tris.push_back({a, b, d});
      if (r + 1 < rings)
        tris.push_back({b, c, d});
    }
  return tris;
}

std::filesystem::path writeTerrainObj(const std::filesystem::path &directory,
                                      int n) {
  std::filesystem::create_directories(directory);
  std::ofstream(directory / "terrain.mtl")
      << "newmtl ground\nKa 0.1 0.1 0.1\nKd 0.4 0.6 0.3\n"
         "Ks 0 0 0\nillum 1\n";
  std::filesystem::path obj = directory / "terrain.obj";
  FILE *out = std::fopen(obj.c_str(), "w");
  std::fprintf(out, "mtllib terrain.mtl\n");
  auto height = [](double x, double y) {
    return 2.0 * std::sin(x * 0.05) * std::cos(y * 0.07) +
           0.5 * std::sin(x * 0.31 + y * 0.17);
  };
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x)
      std::fprintf(out, "v %d %.5f %d\n", x, height(x, y), y);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x)
      std::fprintf(out, "vt %.6f %.6f\n", double(x) / n, double(y) / n);
  std::fprintf(out, "vn 0 1 0\n");
  std::fprintf(out, "usemtl ground\n");
  auto index = [&](int x, int y) { return y * (n + 1) + x + 1; };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      int a = index(x, y), b = index(x + 1, y), c = index(x + 1, y + 1),
          d = index(x, y + 1);
      std::fprintf(out,
                   "f %d/%d/1 %d/%d/1 %d/%d/1\nf %d/%d/1 %d/%d/1 %d/%d/1\n", a,
                   a, b, b, c, c, a, a, c, c, d, d);
    }
  std::fclose(out);
  return obj;
}

} // namespace trax::scene::bench
