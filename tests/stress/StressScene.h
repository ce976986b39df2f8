// Closed meshes with shared vertices (subdivided icosphere, tessellated cube),
// written as OBJ and loaded by the scene library into simtrax's global-memory
// layout with its BVH (test::LoadedScene), so the stress tests run the
// runtime's traversal (trax::rt::Bvh) on them.
#pragma once

#include "RtTestSupport.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace trax::stress {

struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> faces; // counter-clockwise seen from outside
};

// The icosahedron subdivided `levels` times, every vertex on the unit sphere
// (20 * 4^levels faces; each edge's midpoint vertex is shared by both faces).
inline Mesh icosphere(int levels) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  Mesh m;
  m.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto normalise = [](std::array<double, 3> v) {
    double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return std::array<double, 3>{v[0] / l, v[1] / l, v[2] / l};
  };
  for (auto &v : m.vertices)
    v = normalise(v);
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto [it, fresh] = midpoints.try_emplace(key, 0);
      if (fresh) {
        const auto &p = m.vertices[a], &q = m.vertices[b];
        m.vertices.push_back(normalise(
            {(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2}));
        it->second = static_cast<int>(m.vertices.size()) - 1;
      }
      return it->second;
    };
    std::vector<std::array<int, 3>> next;
    for (auto [a, b, c] : m.faces) {
      int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.faces = std::move(next);
  }
  return m;
}

// The cube [-1, 1]^3 with each face an n x n grid of quads split in two.
inline Mesh tessellatedCube(int n) {
  Mesh m;
  std::map<std::array<int, 3>, int> index; // lattice point -> vertex
  auto vertex = [&](int i, int j, int k) {
    auto [it, fresh] = index.try_emplace({i, j, k}, 0);
    if (fresh) {
      m.vertices.push_back({2.0 * i / n - 1, 2.0 * j / n - 1, 2.0 * k / n - 1});
      it->second = static_cast<int>(m.vertices.size()) - 1;
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          auto at = [&](int da, int db) {
            std::array<int, 3> p;
            p[axis] = side * n;
            p[(axis + 1) % 3] = a + da;
            p[(axis + 2) % 3] = b + db;
            return vertex(p[0], p[1], p[2]);
          };
          int v00 = at(0, 0), v10 = at(1, 0), v11 = at(1, 1), v01 = at(0, 1);
          if (side) {
            m.faces.push_back({v00, v10, v11});
            m.faces.push_back({v00, v11, v01});
          } else {
            m.faces.push_back({v00, v11, v10});
            m.faces.push_back({v00, v01, v11});
          }
        }
  return m;
}

// Rotated about a fixed, non-axis direction (so no face is axis-aligned unless
// `rotate` is false), scaled, then translated.
inline Mesh placed(Mesh m, double scale, std::array<double, 3> offset,
                   bool rotate) {
  // Rotation by 0.7 rad about the unit axis (1, 2, 3) / sqrt(14).
  double k[3] = {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)};
  double c = std::cos(0.7), s = std::sin(0.7);
  for (auto &v : m.vertices) {
    double p[3] = {v[0], v[1], v[2]};
    if (rotate) {
      double kp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2];
      double cr[3] = {k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2],
                      k[0] * p[1] - k[1] * p[0]};
      for (int i = 0; i < 3; ++i)
        p[i] = p[i] * c + cr[i] * s + k[i] * kp * (1 - c);
    }
    for (int i = 0; i < 3; ++i)
      v[i] = p[i] * scale + offset[i];
  }
  return m;
}

// A unit mesh as the scale sweeps place it: scaled, rotated, and moved
// `translation` along (0.6, -0.48, 0.64), a unit direction with no zero
// coordinate; `center` is where the origin went, in float.
struct Placement {
  Mesh mesh;
  Point center;
};

inline Placement placedAlongDiagonal(const Mesh &unitMesh, double scale,
                                     double translation) {
  std::array<double, 3> offset = {0.6 * translation, -0.48 * translation,
                                  0.64 * translation};
  return {placed(unitMesh, scale, offset, true),
          Point(float(offset[0]), float(offset[1]), float(offset[2]))};
}

// Beyond a translation of 1000 times the scale the float vertices are too
// coarse to describe the mesh.
inline bool describable(double scale, double translation) {
  return translation <= 1000 * scale;
}

// The mesh's vertices rounded to float, as the scene holds them.
inline std::vector<std::array<float, 3>> floatVertices(const Mesh &m) {
  std::vector<std::array<float, 3>> out;
  for (const auto &v : m.vertices)
    out.push_back({float(v[0]), float(v[1]), float(v[2])});
  return out;
}

// The mesh's global memory (BVH included), loaded from an OBJ written with
// exact float digits to a scratch file.
class MeshScene : public test::LoadedScene {
public:
  // The scratch directory, a temporary of the mem-initializer, lives until the
  // scene is loaded.
  explicit MeshScene(const Mesh &mesh)
      : LoadedScene(writeObj(mesh, test::ScratchDirectory("trax-stress") /
                                       "mesh.obj")) {}

private:
  static std::filesystem::path writeObj(const Mesh &mesh,
                                        const std::filesystem::path &model) {
    std::FILE *obj = std::fopen(model.c_str(), "w");
    if (!obj)
      throw std::runtime_error("cannot write " + model.string());
    for (const auto &v : floatVertices(mesh))
      std::fprintf(obj, "v %.9g %.9g %.9g\n", v[0], v[1], v[2]);
    for (const auto &f : mesh.faces)
      std::fprintf(obj, "f %d %d %d\n", f[0] + 1, f[1] + 1, f[2] + 1);
    std::fclose(obj);
    return model;
  }
};

} // namespace trax::stress
