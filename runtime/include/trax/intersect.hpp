// Robust ray-tracing building blocks (namespace trax::rt): ray/sphere
// (Ray Tracing Gems ch. 7), ray/box slabs (Ize 2013), watertight
// ray/triangle (Woop et al. 2013), ulp-based secondary-ray origins (Ray
// Tracing Gems ch. 6) and BVH traversal over the scene in global memory.
#pragma once

#include "trax/rt/box.hpp"
#include "trax/rt/bvh.hpp"
#include "trax/rt/offset.hpp"
#include "trax/rt/sphere.hpp"
#include "trax/rt/triangle.hpp"
