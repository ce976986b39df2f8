// Builds TRaX global memory from a scene, word for word in simtrax's layout
// (see docs/memory-layout.md), skipping the parts the program never reads.
#pragma once

#include "trax/MemoryImage.h"
#include "trax/scene/SceneOptions.h"

#include <iosfwd>

namespace trax::scene {

// Header slots simtrax fills that runtime/include/trax/slots.h does not name.
inline constexpr int kSlotStartCosts = 22;
inline constexpr int kSlotRotationLog2 = 23;
inline constexpr int kSlotStartAltBvh = 24;
inline constexpr int kSlotRotationThreads = 25;
inline constexpr int kSlotStartSubtreeSizes = 26;
inline constexpr int kSlotStartRotatedFlags = 27;
inline constexpr int kSlotStartParentPointers = 32;
inline constexpr int kSlotStartSubtreeIds = 33;
inline constexpr int kSlotNumSubtrees = 34;
inline constexpr int kSlotStartVertexNormals = 36;
inline constexpr int kSlotNumInteriorSubtrees = 37;

inline constexpr int kMaterialWords = 25;
inline constexpr int kNodeWords = 8;
inline constexpr int kTriangleWords = 11;
inline constexpr int kCornerAttributeWords =
    9; // texture coordinates or normals per triangle

// What was loaded, for reports and benchmarks.
struct SceneStats {
  bool modelParsed = false;
  uint64_t triangles = 0, nodes = 0, materials = 0, textures = 0;
  double parseSeconds = 0, bvhSeconds = 0, layoutSeconds = 0;
};

// Fills `image` (fresh, header only) and returns what it did. Throws SceneError
// for bad or missing files, for a program that reads a part whose file was not
// given, and for a scene larger than options.memoryWords.
SceneStats buildSceneMemory(const SceneOptions &options, MemoryImage &image);

// The same, for a caller that has set the header and allocated the frame buffer
// itself (trax-sim's sim::addFrameBuffer): builds every later part, END_MEMORY
// and MEM_SIZE.
SceneStats addSceneParts(const SceneOptions &options, MemoryImage &image);

// trax-sim --explain-layout: one line per part, built or skipped, address and
// size.
void explainLayout(const MemoryImage &image, std::ostream &out);

} // namespace trax::scene
