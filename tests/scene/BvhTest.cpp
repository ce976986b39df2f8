// BVH builder: structure invariants, determinism across thread counts,
// traversal equal to brute force on random rays.
#include "trax/scene/Bvh.h"
#include "trax/scene/BvhTraversal.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <random>

using namespace trax::scene;

namespace {

std::vector<TrianglePoints> randomTriangles(size_t count, unsigned seed,
                                            float size = 0.05f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-1.f, 1.f), off(-size, size);
  std::vector<TrianglePoints> tris(count);
  for (auto &t : tris) {
    glm::vec3 c(pos(rng), pos(rng), pos(rng));
    for (auto &p : t)
      p = c + glm::vec3(off(rng), off(rng), off(rng));
  }
  return tris;
}

std::vector<Aabb> boundsOf(const std::vector<TrianglePoints> &tris) {
  std::vector<Aabb> boxes(tris.size());
  for (size_t i = 0; i < tris.size(); ++i)
    for (const auto &p : tris[i])
      boxes[i].extend(p);
  return boxes;
}

// Every triangle in exactly one leaf, every node reached once, children inside
// parents, simtrax's numbering (left child odd, right = left + 1).
void expectValid(const Bvh &bvh, const std::vector<Aabb> &boxes,
                 int maxLeafSize) {
  ASSERT_FALSE(bvh.nodes.empty());
  std::vector<int> seenTri(boxes.size(), 0), seenNode(bvh.nodes.size(), 0);
  ASSERT_EQ(bvh.order.size(), boxes.size());
  std::vector<uint32_t> stack = {0};
  uint32_t nextLeafStart = 0;
  while (!stack.empty()) {
    uint32_t n = stack.back();
    stack.pop_back();
    ASSERT_LT(n, bvh.nodes.size());
    ++seenNode[n];
    const BvhNode &node = bvh.nodes[n];
    if (node.isLeaf()) {
      ASSERT_GT(node.count, 0);
      ASSERT_LE(node.count, std::max(maxLeafSize, 1));
      EXPECT_EQ(node.first, nextLeafStart) << "leaves follow depth-first order";
      nextLeafStart += node.count;
      Aabb box;
      for (int32_t i = 0; i < node.count; ++i) {
        uint32_t id = bvh.order[node.first + i];
        ++seenTri[id];
        box.extend(boxes[id]);
      }
      EXPECT_EQ(box.min, node.bounds.min);
      EXPECT_EQ(box.max, node.bounds.max);
      continue;
    }
    ASSERT_EQ(node.first % 2, 1u);
    ASSERT_GT(node.first, n);
    Aabb box;
    for (uint32_t c : {node.first, node.first + 1}) {
      box.extend(bvh.nodes[c].bounds);
      for (int k = 0; k < 3; ++k) {
        EXPECT_LE(node.bounds.min[k], bvh.nodes[c].bounds.min[k]);
        EXPECT_GE(node.bounds.max[k], bvh.nodes[c].bounds.max[k]);
      }
    }
    EXPECT_EQ(box.min, node.bounds.min);
    EXPECT_EQ(box.max, node.bounds.max);
    stack.push_back(node.first + 1);
    stack.push_back(node.first);
  }
  for (int s : seenTri)
    ASSERT_EQ(s, 1);
  for (int s : seenNode)
    ASSERT_EQ(s, 1);
}

TEST(Bvh, RandomTrianglesGiveAValidTree) {
  auto tris = randomTriangles(20000, 1);
  auto boxes = boundsOf(tris);
  Bvh bvh = buildBvh(boxes);
  expectValid(bvh, boxes, 8);
  EXPECT_GT(bvh.sahCost(), 1.0);
  EXPECT_LT(bvh.sahCost(), 200.0)
      << "a binned SAH tree over uniform triangles is cheap";
}

TEST(Bvh, SmallAndDegenerateInputs) {
  for (size_t n : {1, 2, 3, 9, 17}) {
    auto tris = randomTriangles(n, unsigned(n));
    auto boxes = boundsOf(tris);
    expectValid(buildBvh(boxes), boxes, 8);
  }
  // All triangles identical: no SAH split exists, yet leaves stay small.
  std::vector<TrianglePoints> same(100, TrianglePoints{glm::vec3(0, 0, 0),
                                                       glm::vec3(1, 0, 0),
                                                       glm::vec3(0, 1, 0)});
  auto boxes = boundsOf(same);
  BvhBuildOptions options;
  options.maxLeafSize = 4;
  expectValid(buildBvh(boxes, options), boxes, 4);
  // Flat geometry (zero area along one axis).
  auto flat = randomTriangles(500, 3);
  for (auto &t : flat)
    for (auto &p : t)
      p.z = 0;
  auto flatBoxes = boundsOf(flat);
  expectValid(buildBvh(flatBoxes), flatBoxes, 8);
}

TEST(Bvh, DeterministicWhateverTheThreadCount) {
  auto tris = randomTriangles(150000, 5); // large enough for the parallel paths
  auto boxes = boundsOf(tris);
  Bvh parallel = buildBvh(boxes);
  Bvh serial;
  tbb::task_arena one(1);
  one.execute([&] { serial = buildBvh(boxes); });
  ASSERT_EQ(parallel.nodes.size(), serial.nodes.size());
  EXPECT_EQ(parallel.order, serial.order);
  for (size_t i = 0; i < serial.nodes.size(); ++i) {
    ASSERT_EQ(parallel.nodes[i].count, serial.nodes[i].count) << i;
    ASSERT_EQ(parallel.nodes[i].first, serial.nodes[i].first) << i;
    ASSERT_EQ(parallel.nodes[i].bounds.min, serial.nodes[i].bounds.min) << i;
    ASSERT_EQ(parallel.nodes[i].bounds.max, serial.nodes[i].bounds.max) << i;
  }
  expectValid(parallel, boxes, 8);
}

TEST(Bvh, TraversalEqualsBruteForce) {
  auto tris = randomTriangles(3000, 11, 0.1f);
  Bvh bvh = buildBvh(boundsOf(tris));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> pos(-1.5f, 1.5f), dir(-1.f, 1.f);
  int hits = 0;
  TraversalStats stats;
  for (int r = 0; r < 3000; ++r) {
    glm::vec3 o(pos(rng), pos(rng), pos(rng)), d(dir(rng), dir(rng), dir(rng));
    RayHit fast = closestHit(bvh, tris, o, d, 0.f, 1e30f, &stats);
    RayHit slow = closestHitBruteForce(tris, o, d, 0.f, 1e30f);
    ASSERT_EQ(fast.triangle, slow.triangle) << "ray " << r;
    if (fast.triangle >= 0) {
      EXPECT_EQ(fast.t, slow.t);
      ++hits;
    }
  }
  EXPECT_GT(hits, 300);
  EXPECT_LT(stats.trianglesTested, 3000ull * 3000 / 10)
      << "the tree prunes most triangles";
}

TEST(Bvh, AxisAlignedRaysThroughSharedEdges) {
  // A grid of quads; rays along -z through vertices and edges must find the
  // same triangle as brute force (ties go to the lowest index).
  std::vector<TrianglePoints> tris;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      glm::vec3 a(x, y, 0), b(x + 1, y, 0), c(x + 1, y + 1, 0), d(x, y + 1, 0);
      tris.push_back({a, b, c});
      tris.push_back({a, c, d});
    }
  Bvh bvh = buildBvh(boundsOf(tris));
  for (int y = 0; y <= 16; ++y)
    for (int x = 0; x <= 16; ++x) {
      glm::vec3 o(x * 0.5f, y * 0.5f, 5.f), d(0, 0, -1);
      RayHit fast = closestHit(bvh, tris, o, d, 0.f, 1e30f);
      RayHit slow = closestHitBruteForce(tris, o, d, 0.f, 1e30f);
      ASSERT_EQ(fast.triangle, slow.triangle) << x << "," << y;
    }
}

} // namespace
