// The --host build loads a scene with trax-sim's own loader: a program that walks the header
// and the scene's parts prints the same on both. Without the backend, the host run alone is
// checked against the Cornell box's known counts.
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 1 --tps 1 --model %shared/scenes/cornell/CornellBox.obj --view-file %shared/scenes/cornell/cornell.view --light-file %shared/scenes/cornell/cornell.light > %t.host.txt
// RUN: FileCheck %s < %t.host.txt
// RUN: %if trax-backend && trax-ld && trax-sim %{ trax-cc %s -o %t.trax %}
// RUN: %if trax-backend && trax-ld && trax-sim %{ trax-sim %t.trax -q --tms 1 --tps 1 --model %shared/scenes/cornell/CornellBox.obj --view-file %shared/scenes/cornell/cornell.view --light-file %shared/scenes/cornell/cornell.light > %t.sim.txt %}
// RUN: %if trax-backend && trax-ld && trax-sim %{ diff %t.host.txt %t.sim.txt %}
// REQUIRES: trax-cc
#include "trax.hpp"

void trax_main() {
  printf("%d x %d, %d TMs\n", GetXRes(), GetYRes(), GetNumTMs());
  // CHECK: 128 x 128, 1 TMs
  int triangles = GetNumTriangles();
  printf("triangles %d, materials %d, nodes %d\n", triangles, GetNumMaterials(),
         loadi(0, TRAX_NUM_NODES));
  // CHECK-NEXT: triangles 32, materials {{[0-9]+}}, nodes {{[0-9]+}}
  int camera = GetCamera();
  printf("eye %.3f %.3f %.3f\n", loadf(camera, 0), loadf(camera, 1), loadf(camera, 2));
  // CHECK-NEXT: eye {{.*}}
  int light = GetLight();
  printf("light %.3f %.3f %.3f\n", loadf(light, 0), loadf(light, 1), loadf(light, 2));
  // CHECK-NEXT: light {{.*}}
  // The first triangle's corners, through the typed global-memory API.
  trax::global<trax::Point> corners(GetStartTriangles());
  for (int i = 0; i < 3; ++i) {
    trax::Point p = corners.load(i);
    printf("p%d %.3f %.3f %.3f\n", i, p.x, p.y, p.z);
  }
  // CHECK-NEXT: p0
  // CHECK-NEXT: p1
  // CHECK-NEXT: p2
  // A BVH walk: every triangle is in exactly one leaf.
  int bvh = GetBVH(), stack[64], top = 0, found = 0;
  stack[top++] = 0;
  while (top > 0) {
    int node = bvh + 8 * stack[--top];
    int children = loadi(node, 6), start = loadi(node, 7);
    if (children < 0) {
      stack[top++] = start;
      stack[top++] = start + 1;
    } else {
      found += children;
    }
  }
  printf("leaves hold %d of %d triangles\n", found, triangles);
  // CHECK-NEXT: leaves hold 32 of 32 triangles
}
