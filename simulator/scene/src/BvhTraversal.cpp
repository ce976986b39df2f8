#include "trax/scene/BvhTraversal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace trax::scene {

bool intersectTriangle(const TrianglePoints &tri, const glm::vec3 &origin,
                       const glm::vec3 &direction, float tMin, float &t) {
  glm::vec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
  glm::vec3 p = glm::cross(direction, e2);
  float det = glm::dot(e1, p);
  if (det == 0 || !std::isfinite(det))
    return false;
  float inv = 1.0f / det;
  glm::vec3 s = origin - tri[0];
  float u = glm::dot(s, p) * inv;
  if (u < 0 || u > 1)
    return false;
  glm::vec3 q = glm::cross(s, e1);
  float v = glm::dot(direction, q) * inv;
  if (v < 0 || u + v > 1)
    return false;
  t = glm::dot(e2, q) * inv;
  return t > tMin;
}

namespace {

bool hitsBox(const Aabb &box, const glm::vec3 &origin, const glm::vec3 &inverse,
             float tMax) {
  float t0 = 0, t1 = tMax;
  for (int axis = 0; axis < 3; ++axis) {
    float a = (box.min[axis] - origin[axis]) * inverse[axis];
    float b = (box.max[axis] - origin[axis]) * inverse[axis];
    if (std::isnan(a) ||
        std::isnan(b)) // origin on a slab plane of a zero direction
      continue;
    if (a > b)
      std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

void consider(RayHit &best, int64_t index, float t) {
  if (t < best.t || (t == best.t && index < best.triangle))
    best = {index, t};
}

} // namespace

RayHit closestHit(const Bvh &bvh, std::span<const TrianglePoints> triangles,
                  const glm::vec3 &origin, const glm::vec3 &direction,
                  float tMin, float tMax, TraversalStats *stats) {
  RayHit best{-1, tMax};
  if (bvh.nodes.empty())
    return {};
  glm::vec3 inverse = 1.0f / direction;
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BvhNode &node = bvh.nodes[stack[--top]];
    if (stats)
      ++stats->nodesVisited;
    // Grow the box by a relative margin so that rounding never loses a hit on
    // its face.
    Aabb grown = node.bounds;
    glm::vec3 margin =
        (glm::abs(grown.min) + glm::abs(grown.max)) * 1e-6f + 1e-30f;
    grown.min -= margin;
    grown.max += margin;
    if (!hitsBox(grown, origin, inverse, best.t))
      continue;
    if (node.isLeaf()) {
      for (int32_t i = 0; i < node.count; ++i) {
        uint32_t id = bvh.order[node.first + i];
        if (stats)
          ++stats->trianglesTested;
        float t;
        if (intersectTriangle(triangles[id], origin, direction, tMin, t) &&
            t <= best.t)
          consider(best, id, t);
      }
    } else if (top + 2 <= 128) {
      stack[top++] = node.first + 1;
      stack[top++] = node.first;
    }
  }
  return best.triangle < 0 ? RayHit{} : best;
}

RayHit closestHitBruteForce(std::span<const TrianglePoints> triangles,
                            const glm::vec3 &origin, const glm::vec3 &direction,
                            float tMin, float tMax) {
  RayHit best{-1, tMax};
  for (size_t i = 0; i < triangles.size(); ++i) {
    float t;
    if (intersectTriangle(triangles[i], origin, direction, tMin, t) &&
        t <= best.t)
      consider(best, static_cast<int64_t>(i), t);
  }
  return best.triangle < 0 ? RayHit{} : best;
}

} // namespace trax::scene
