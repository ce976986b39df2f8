// Everything the scene loader needs to build global memory: the files and
// numbers of trax-sim's scene options (simtrax's spelling and defaults) and the
// program's slot mask.
#pragma once

#include "trax/scene/Bvh.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>

namespace trax::scene {

struct SceneOptions {
  std::optional<std::filesystem::path> model;     // --model FILE.obj
  std::optional<std::filesystem::path> viewFile;  // --view-file
  std::optional<std::filesystem::path> lightFile; // --light-file
  int width = 128, height = 128;                  // --width, --height
  int rayDepth = 1;                               // --ray-depth
  int numSamples = 1;                             // --num-samples
  float epsilon = 1e-4f;                          // --epsilon
  float farValue = 1000.f;                        // --far-value
  glm::vec3 background{1.0f};                     // --background r g b
  // simtrax's light when no --light-file is given (its Sponza default).
  glm::vec3 defaultLight{7.97f, 1.4f, -1.74f};
  int numTMs = 1;     // header slot NUM_TMS
  int numThreads = 1; // all threads of the chip (simtrax's rotation slots)
  uint64_t memoryWords =
      536870912; // global memory size; MEM_SIZE = memoryWords - 1
  // The header slots the program reads (ELF section .trax.slots, bit k = slot
  // k); absent: build every part the given files allow.
  std::optional<uint64_t> slotsRead;
  BvhBuildOptions bvh;
};

} // namespace trax::scene
