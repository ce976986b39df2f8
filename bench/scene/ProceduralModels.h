// Large test models made on the fly, so that the benchmarks need no data files.
#pragma once

#include "trax/scene/BvhTraversal.h"

#include <filesystem>
#include <vector>

namespace trax::scene::bench {

// A UV sphere of radius 1 with 2 * rings * segments triangles (minus the pole
// slivers).
std::vector<TrianglePoints> tessellatedSphere(int rings, int segments);

// A height-field terrain of 2 * n * n triangles over [0, n]^2, written as an
// OBJ file with an .mtl, vertex normals and texture coordinates. Returns the
// .obj path.
std::filesystem::path writeTerrainObj(const std::filesystem::path &directory,
                                      int n);

} // namespace trax::scene::bench
