// A ray caster written with the program builder (until trax-cc builds the
// samples): each thread takes pixels with atomicinc, shoots a primary ray
// through simtrax's camera, walks the BVH in global memory (slab tests, a stack
// in the local store, Moeller-Trumbore triangles) and casts a shadow ray to the
// light; the pixel is the hit material's Kd, dimmed in shadow, or black. The
// workload of the cycle-level benchmark and of its tests.
#pragma once

#include "trax/sim/ProgramBuilder.h"

namespace trax::timing::bench {

sim::ProgramBuilder rayCastProgram();

} // namespace trax::timing::bench
