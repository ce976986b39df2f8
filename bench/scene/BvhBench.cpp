// BVH build speed (goal: over 1M triangles per second on 2 cores) and quality:
// simtrax's SAH cost and the nodes and triangles a closest-hit traversal visits
// per ray.
#include "ProceduralModels.h"
#include "trax/scene/Bvh.h"
#include "trax/scene/BvhTraversal.h"

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>
#include <tbb/task_arena.h>

#include <map>
#include <random>

using namespace trax::scene;

namespace {

std::vector<Aabb> boundsOf(const std::vector<TrianglePoints> &tris) {
  std::vector<Aabb> boxes(tris.size());
  for (size_t i = 0; i < tris.size(); ++i)
    for (const auto &p : tris[i])
      boxes[i].extend(p);
  return boxes;
}

// Sphere with about `triangles` triangles.
const std::vector<TrianglePoints> &sphere(int64_t triangles) {
  static std::map<int64_t, std::vector<TrianglePoints>> cache;
  auto &tris = cache[triangles];
  if (tris.empty()) {
    int rings = static_cast<int>(std::sqrt(triangles / 4.0));
    tris = bench::tessellatedSphere(rings, 2 * rings);
  }
  return tris;
}

void BM_BuildBvh(benchmark::State &state) {
  const auto &tris = sphere(state.range(0));
  std::vector<Aabb> boxes = boundsOf(tris);
  Bvh bvh;
  for (auto _ : state) {
    bvh = buildBvh(boxes);
    benchmark::DoNotOptimize(bvh.nodes.data());
  }
  state.SetItemsProcessed(state.iterations() * int64_t(tris.size()));
  state.counters["triangles"] = double(tris.size());
  state.counters["nodes"] = double(bvh.nodes.size());
  state.counters["SAH"] = bvh.sahCost();
}
BENCHMARK(BM_BuildBvh)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same on one thread: the per-core speed, independent of how busy the
// machine is.
void BM_BuildBvhOneThread(benchmark::State &state) {
  const auto &tris = sphere(state.range(0));
  std::vector<Aabb> boxes = boundsOf(tris);
  tbb::task_arena one(1);
  for (auto _ : state)
    one.execute(
        [&] { benchmark::DoNotOptimize(buildBvh(boxes).nodes.size()); });
  state.SetItemsProcessed(state.iterations() * int64_t(tris.size()));
}
BENCHMARK(BM_BuildBvhOneThread)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Quality against the number of SAH bins (simtrax swept every primitive, the
// limit of many bins): SAH cost and traversal work per ray on the same rays.
void BM_BvhBins(benchmark::State &state) {
  const auto &tris = sphere(200000);
  BvhBuildOptions options;
  options.bins = static_cast<int>(state.range(0));
  Bvh bvh;
  for (auto _ : state)
    bvh = buildBvh(boundsOf(tris), options);
  std::mt19937 rng(1);
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> jitter(-0.8f, 0.8f);
  TraversalStats stats;
  const int rays = 20000;
  for (int r = 0; r < rays; ++r) {
    glm::vec3 o =
        glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng))) * 3.0f;
    glm::vec3 d = glm::vec3(jitter(rng), jitter(rng), jitter(rng)) - o;
    closestHit(bvh, tris, o, d, 0.f, 1e30f, &stats);
  }
  state.counters["SAH"] = bvh.sahCost();
  state.counters["nodes/ray"] = double(stats.nodesVisited) / rays;
  state.counters["tris/ray"] = double(stats.trianglesTested) / rays;
}
BENCHMARK(BM_BvhBins)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Unit(benchmark::kMillisecond);

// Rays from outside the sphere towards random points near it: half hit, half
// graze or miss.
void BM_TraverseBvh(benchmark::State &state) {
  const auto &tris = sphere(state.range(0));
  Bvh bvh = buildBvh(boundsOf(tris));
  std::mt19937 rng(1);
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> jitter(-0.8f, 0.8f);
  std::vector<std::pair<glm::vec3, glm::vec3>> rays(4096);
  for (auto &[o, d] : rays) {
    glm::vec3 dir =
        glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
    o = dir * 3.0f;
    d = glm::vec3(jitter(rng), jitter(rng), jitter(rng)) - o;
  }
  TraversalStats stats;
  uint64_t rayCount = 0, hits = 0;
  for (auto _ : state)
    for (const auto &[o, d] : rays) {
      RayHit hit = closestHit(bvh, tris, o, d, 0.f, 1e30f, &stats);
      hits += hit.triangle >= 0;
      ++rayCount;
    }
  state.SetItemsProcessed(int64_t(rayCount));
  state.counters["nodes/ray"] = double(stats.nodesVisited) / rayCount;
  state.counters["tris/ray"] = double(stats.trianglesTested) / rayCount;
  state.counters["hit%"] = 100.0 * hits / rayCount;
  state.counters["SAH"] = bvh.sahCost();
}
BENCHMARK(BM_TraverseBvh)->Arg(1000000)->Unit(benchmark::kMillisecond);

} // namespace
