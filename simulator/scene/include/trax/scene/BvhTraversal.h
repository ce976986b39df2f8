// Host-side closest-hit traversal of a Bvh, counting the work it does (for the
// BVH quality benchmark and for tests that compare against brute force).
#pragma once

#include "trax/scene/Bvh.h"

#include <array>
#include <cstdint>
#include <span>

namespace trax::scene {

using TrianglePoints = std::array<glm::vec3, 3>;

struct RayHit {
  int64_t triangle = -1; // index into the triangle list, -1 = miss
  float t = 0;
};

struct TraversalStats {
  uint64_t nodesVisited = 0, trianglesTested = 0;
};

// Moller-Trumbore in float; hits with t in (tMin, tMax) count. Ties keep the
// lowest index.
bool intersectTriangle(const TrianglePoints &tri, const glm::vec3 &origin,
                       const glm::vec3 &direction, float tMin, float &t);

RayHit closestHit(const Bvh &bvh, std::span<const TrianglePoints> triangles,
                  const glm::vec3 &origin, const glm::vec3 &direction,
                  float tMin, float tMax, TraversalStats *stats = nullptr);

RayHit closestHitBruteForce(std::span<const TrianglePoints> triangles,
                            const glm::vec3 &origin, const glm::vec3 &direction,
                            float tMin, float tMax);

} // namespace trax::scene
