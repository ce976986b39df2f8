#include "SceneCli.h"

#include "trax/scene/SceneMemory.h"

#include <cstdio>
#include <memory>

namespace trax::simtool {
namespace {

struct SceneArgs {
  std::string model, viewFile, lightFile;
  int rayDepth = 1, numSamples = 1;
  float epsilon = 1e-4f, farValue = 1000.f;
  std::vector<float> background = {1.f, 1.f, 1.f};
  bool noScene = false;
};

} // namespace

void addSceneOptions(CLI::App &app, Options &o) {
  auto args = std::make_shared<SceneArgs>();
  const char *group = "Scene";
  app.add_option("--model", args->model,
                 "scene model (.obj, with its .mtl and textures)")
      ->group(group);
  app.add_option(
         "--view-file", args->viewFile,
         "camera: eye, gaze, up, aperture, left right bottom top, distance")
      ->group(group);
  app.add_option("--light-file", args->lightFile, "point light position: x y z")
      ->group(group);
  app.add_option("--ray-depth", args->rayDepth,
                 "RAY_DEPTH header slot (default 1)")
      ->check(CLI::Range(0, 1 << 20))
      ->group(group);
  app.add_option("--num-samples", args->numSamples,
                 "NUM_SAMPLES header slot (default 1)")
      ->check(CLI::Range(0, 1 << 20))
      ->group(group);
  app.add_option("--epsilon", args->epsilon,
                 "EPSILON header slot (default 1e-4)")
      ->group(group);
  app.add_option("--far-value", args->farValue,
                 "camera far distance (default 1000)")
      ->group(group);
  app.add_option("--background", args->background,
                 "background colour r g b (default 1 1 1)")
      ->expected(3)
      ->group(group);
  app.add_flag("--no-scene", args->noScene,
               "ignore --model, --view-file and --light-file")
      ->group(group);
  app.add_flag("--explain-layout", o.explainLayout,
               "print each global-memory part (built or skipped, address, "
               "words) and exit")
      ->group(group);

  o.imageParts.push_back([&o, args](MemoryImage &image,
                                    const sim::Program &program) {
    scene::SceneOptions s;
    if (!args->noScene) {
      if (!args->model.empty())
        s.model = args->model;
      if (!args->viewFile.empty())
        s.viewFile = args->viewFile;
      if (!args->lightFile.empty())
        s.lightFile = args->lightFile;
    }
    s.width = static_cast<int>(o.width);
    s.height = static_cast<int>(o.height);
    s.rayDepth = args->rayDepth;
    s.numSamples = args->numSamples;
    s.epsilon = args->epsilon;
    s.farValue = args->farValue;
    s.background = {args->background[0], args->background[1],
                    args->background[2]};
    s.numTMs = static_cast<int>(o.chip.tms);
    s.numThreads = static_cast<int>(o.chip.tms * o.chip.tps);
    s.memoryWords = o.chip.globalWords;
    s.slotsRead = program.slotMask;
    scene::SceneStats stats = scene::addSceneParts(s, image);
    if (stats.modelParsed && !o.quiet && !o.explainLayout)
      std::fprintf(
          stderr,
          "trax-sim: scene %s: %llu triangles, %llu materials, %llu BVH nodes "
          "(parse %.3f s, BVH %.3f s)\n",
          args->model.c_str(), static_cast<unsigned long long>(stats.triangles),
          static_cast<unsigned long long>(stats.materials),
          static_cast<unsigned long long>(stats.nodes), stats.parseSeconds,
          stats.bvhSeconds);
  });
}

} // namespace trax::simtool
