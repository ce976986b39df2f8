// simtrax's legacy names that work: FLOAT_MAX (a float constant), profile() (a no-op
// marker) and the header-slot macros, whose words hold what simtrax's loader put there
// for a default scene. Run on trax-sim with the Cornell box; the --host build prints the
// same bytes.
// RUN: trax-cc -O2 %s -o %t.trax
// RUN: trax-sim %t.trax -q --tms 1 --tps 1 --model %trax_src/samples/cornell/cornell.obj --view-file %trax_src/samples/cornell/cornell.view --light-file %trax_src/samples/cornell/cornell.light > %t.sim.txt
// RUN: FileCheck %s < %t.sim.txt
// RUN: trax-cc --host %s -o %t.host
// RUN: %t.host --tms 1 --tps 1 --model %trax_src/samples/cornell/cornell.obj --view-file %trax_src/samples/cornell/cornell.view --light-file %trax_src/samples/cornell/cornell.light > %t.host.txt
// RUN: diff %t.sim.txt %t.host.txt
// profile() leaves nothing behind, not even at -O0.
// RUN: trax-cc -O0 -emit-llvm %s -o - | FileCheck %s --check-prefix=IR
// REQUIRES: trax-cc, trax-backend, trax-ld, trax-sim
#include "trax.hpp"

// FLOAT_MAX is a float constant expression (simtrax's 1e36, rounded to float).
static_assert(__is_same(decltype(FLOAT_MAX), float));
static_assert(FLOAT_MAX == 1e36f);
constexpr float kHalfFar = FLOAT_MAX * 0.5f;

// The slot numbers are simtrax's.
static_assert(TRAX_START_COSTS == 22 && TRAX_START_ALT_BVH == 24 &&
              TRAX_START_SUBTREE_SIZES == 26 && TRAX_START_PARENT_POINTERS == 32 &&
              TRAX_START_SUBTREE_IDS == 33 && TRAX_NUM_SUBTREES == 34 &&
              TRAX_PACK_SPLIT_AXIS == 38);

void trax_main() {
  profile(0);
  float closest = FLOAT_MAX;
  printf("FLOAT_MAX %e bits %x, half %e, no hit: %d\n", closest,
         __builtin_bit_cast(unsigned, closest), kHalfFar, closest < FLOAT_MAX ? 0 : 1);
  // CHECK: FLOAT_MAX 1.000000e+36 bits 7b4097ce, half 5.000000e+35, no hit: 1

  // Per-node tables: a leaf's SAH cost is its triangle count, an interior node's 0;
  // a node's subtree size counts itself and both children's subtrees.
  int bvh = GetBVH(), nodes = loadi(0, TRAX_NUM_NODES);
  int costs = loadi(0, TRAX_START_COSTS), sizes = loadi(0, TRAX_START_SUBTREE_SIZES);
  int wrongCosts = 0, wrongSizes = 0;
  for (int i = 0; i < nodes; ++i) {
    int children = loadi(bvh + 8 * i, 6), first = loadi(bvh + 8 * i, 7);
    float cost = loadf(costs, i);
    int size = loadi(sizes, i);
    if (cost != (children < 0 ? 0.0f : static_cast<float>(children)))
      ++wrongCosts;
    int expected = children < 0 ? 1 + loadi(sizes, first) + loadi(sizes, first + 1) : 1;
    if (size != expected)
      ++wrongSizes;
  }
  printf("nodes %d: root subtree %d, wrong costs %d, wrong sizes %d, costs after nodes %d\n",
         nodes, loadi(sizes, 0), wrongCosts, wrongSizes, costs > bvh + 8 * nodes ? 1 : 0);
  // CHECK-NEXT: nodes [[NODES:[0-9]+]]: root subtree [[NODES]], wrong costs 0, wrong sizes 0, costs after nodes 1

  // What simtrax's loader wrote without its --subtree-size, --store-parent-pointers,
  // --pack-split-axis and duplicate-BVH options.
  printf("alt bvh %d, parent pointers at nodes end %d, subtree ids %d, subtrees %d, "
         "packed split axis %d\n",
         loadi(0, TRAX_START_ALT_BVH),
         loadi(0, TRAX_START_PARENT_POINTERS) == bvh + 8 * nodes ? 1 : 0,
         loadi(0, TRAX_START_SUBTREE_IDS), loadi(0, TRAX_NUM_SUBTREES),
         loadi(0, TRAX_PACK_SPLIT_AXIS));
  // CHECK-NEXT: alt bvh -1, parent pointers at nodes end 1, subtree ids -1, subtrees 0, packed split axis 0
  profile(0);
}
// IR-LABEL: define {{.*}}void @trax_main()
// IR-NOT: profile
// IR: ret void
