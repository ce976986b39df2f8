// A binary bounding-volume hierarchy over triangles, in simtrax's node order:
// the root is node 0, the two children of an interior node are adjacent (left
// first) and allocated in depth-first order, and leaves refer to consecutive
// runs of `order`.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace trax::scene {

struct Aabb {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{-std::numeric_limits<float>::max()};

  void extend(const glm::vec3 &p);
  void extend(const Aabb &box);
  bool empty() const { return min.x > max.x; }
  // simtrax's BoxArea: 2 (dx dy + dx dz + dy dz); 0 for an empty box.
  float area() const;
  glm::vec3 centre() const { return (min + max) * 0.5f; }
};

struct BvhNode {
  Aabb bounds;
  int32_t count =
      -1; // -1: interior node; otherwise the number of triangles in the leaf
  uint32_t first = 0; // interior: index of the left child (the right is first +
                      // 1); leaf: index into Bvh::order of its first triangle
  bool isLeaf() const { return count >= 0; }
};

struct Bvh {
  std::vector<BvhNode> nodes;
  std::vector<uint32_t> order; // triangle indices in leaf order

  // simtrax's SAH cost (BVH::oldComputeNodeCost with both costs 1): leaf =
  // count * Ci, interior = Ct + (A_left cost_left + A_right cost_right) / A.
  double sahCost(float traversalCost = 1, float intersectionCost = 1) const;
};

struct BvhBuildOptions {
  int bins = 16;       // SAH bins per axis
  int maxLeafSize = 8; // a larger leaf is always split
  float traversalCost = 1,
        intersectionCost = 1; // simtrax's BVH_C_trav, BVH_C_isec
};

// Binned-SAH build, parallel with TBB. Deterministic: the result depends only
// on the input, never on the number of threads or their timing. `bounds` holds
// one box per triangle.
Bvh buildBvh(std::span<const Aabb> bounds, const BvhBuildOptions &options = {});

} // namespace trax::scene
