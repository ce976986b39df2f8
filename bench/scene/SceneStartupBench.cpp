// Start-up time and global memory of a 1M+ triangle scene (procedural terrain
// OBJ) when the program reads everything, only the triangles, or only the frame
// buffer (slot mask).
#include "ProceduralModels.h"
#include "trax/scene/SceneMemory.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

using namespace trax;
using namespace trax::scene;

namespace {

// The generated model, removed when the benchmark exits.
struct TerrainFile {
  std::filesystem::path directory =
      std::filesystem::temp_directory_path() /
      ("trax-scene-bench-" + std::to_string(getpid()));
  std::filesystem::path obj =
      bench::writeTerrainObj(directory, 724); // 1,048,352 triangles
  ~TerrainFile() { std::filesystem::remove_all(directory); }
};

const std::filesystem::path &terrain() {
  static const TerrainFile file;
  return file.obj;
}

// CPU seconds of all threads so far: a figure that, unlike wall time, does not
// depend much on how busy the shared machine is.
double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval &t) { return t.tv_sec + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

uint64_t bits(std::initializer_list<int> slots) {
  uint64_t mask = 0;
  for (int s : slots)
    mask |= uint64_t(1) << s;
  return mask;
}

void startup(benchmark::State &state, std::optional<uint64_t> mask) {
  SceneOptions options;
  options.model = terrain();
  options.width = options.height = 512;
  options.memoryWords = uint64_t(1) << 29;
  options.slotsRead = mask;
  SceneStats stats;
  uint64_t words = 0;
  double cpu = 0;
  for (auto _ : state) {
    double before = processCpuSeconds();
    MemoryImage image;
    stats = buildSceneMemory(options, image);
    words = image.size();
    cpu += processCpuSeconds() - before;
  }
  state.counters["triangles"] = double(stats.triangles);
  state.counters["parse_s"] = stats.parseSeconds;
  state.counters["bvh_s"] = stats.bvhSeconds;
  state.counters["layout_s"] = stats.layoutSeconds;
  state.counters["cpu_s"] = cpu / state.iterations();
  state.counters["MiB"] = words * 4.0 / (1 << 20);
}

void BM_StartupEverything(benchmark::State &state) {
  startup(state, std::nullopt);
}
void BM_StartupRayCaster(benchmark::State &state) {
  // A ray caster: BVH, triangles, materials, camera, light; no z-buffer,
  // tables, normals.
  startup(state, bits({TRAX_XRES, TRAX_YRES, TRAX_START_FB, TRAX_START_SCENE,
                       TRAX_START_MATLS, TRAX_START_LIGHT}));
}
void BM_StartupTrianglesOnly(benchmark::State &state) {
  startup(state,
          bits({TRAX_START_FB, TRAX_START_TRIANGLES, TRAX_NUM_TRIANGLES}));
}
void BM_StartupFrameBufferOnly(benchmark::State &state) {
  startup(state, bits({TRAX_XRES, TRAX_YRES, TRAX_START_FB}));
}
BENCHMARK(BM_StartupEverything)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_StartupRayCaster)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_StartupTrianglesOnly)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_StartupFrameBufferOnly)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();

} // namespace
