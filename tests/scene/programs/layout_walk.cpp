// A TRaX program that walks simtrax's global-memory layout the way a ray tracer does and
// prints every word it finds (floats as their bits), for check_layout_walk.py to compare with
// values computed from the scene files. One thread prints; it reads every header slot, so
// the loader builds every part.
#include "trax.hpp"

namespace {

void words(const char *what, int start, int count) {
  printf("%s %d %d\n", what, start, count);
  for (int i = 0; i < count; ++i)
    printf("%08x\n", loadi(start, i));
}

} // namespace

void trax_main() {
  if (GetThreadID() != 0)
    return;
  for (int slot = 0; slot < 64; ++slot)
    printf("slot %d %08x\n", slot, loadi(0, slot));
  int materials = loadi(0, TRAX_START_MATLS), numMaterials = loadi(0, TRAX_NUM_MATLS);
  words("materials", materials, 25 * numMaterials);
  int nodes = loadi(0, TRAX_START_SCENE), numNodes = loadi(0, TRAX_NUM_NODES);
  words("nodes", nodes, 8 * numNodes);
  int triangles = loadi(0, TRAX_START_TRIANGLES), numTriangles = loadi(0, TRAX_NUM_TRIANGLES);
  words("triangles", triangles, 11 * numTriangles);
  words("texcoords", loadi(0, TRAX_START_TEX_COORDS), 9 * numTriangles);
  words("camera", loadi(0, TRAX_START_CAMERA), 34);
  words("background", loadi(0, TRAX_START_BG), 3);
  words("light", loadi(0, TRAX_START_LIGHT), 3);
  words("permutation", loadi(0, TRAX_START_PERMUTE), 512);
  words("hammersley", loadi(0, TRAX_START_HAMMERSLEY), 512);
  int end = loadi(0, TRAX_END_MEMORY);
  words("queue", end, 2);
  // A traversal as a ray tracer does it: from the root, count the triangles reached.
  int stack[64], top = 0, reached = 0;
  stack[top++] = 0;
  while (top > 0) {
    int node = nodes + 8 * stack[--top];
    int children = loadi(node, 6), first = loadi(node, 7);
    if (children < 0) {
      stack[top++] = first;
      stack[top++] = first + 1;
    } else {
      reached += children;
    }
  }
  printf("reached %d\n", reached);
}
