// Global-memory header slots, numbered as simtrax's trax.hpp numbers them.
// Shared by programs (TRaX and --host builds) and by the simulator's memory loader, so the
// numbers exist once. Plain C so that it can be included anywhere.
#ifndef TRAX_SLOTS_H
#define TRAX_SLOTS_H

#define TRAX_XRES 1
#define TRAX_INV_XRES 2
#define TRAX_F_XRES 3
#define TRAX_YRES 4
#define TRAX_INV_YRES 5
#define TRAX_F_YRES 6
#define TRAX_START_FB 7
#define TRAX_START_SCENE 8
#define TRAX_START_MATLS 9
#define TRAX_START_CAMERA 10
#define TRAX_START_BG 11
#define TRAX_START_LIGHT 12
#define TRAX_START_PERMUTE 13
#define TRAX_END_MEMORY 14
#define TRAX_MEM_SIZE 15
#define TRAX_RAY_DEPTH 16
#define TRAX_NUM_SAMPLES 17
#define TRAX_EPSILON 18
#define TRAX_START_HAMMERSLEY 19
#define TRAX_NUM_NODES 21
#define TRAX_START_COSTS 22 // per-node SAH cost table
#define TRAX_START_ALT_BVH 24 // -1: no second BVH copy is built
#define TRAX_START_SUBTREE_SIZES 26 // per-node subtree size table
#define TRAX_START_TRIANGLES 28
#define TRAX_NUM_TRIANGLES 29
#define TRAX_START_TEX_COORDS 30
#define TRAX_START_ZBUFFER 31
// START_SCENE + 8 x NUM_NODES, as simtrax computes it; no parent table is built there
// (simtrax built one only with --store-parent-pointers or --subtree-size).
#define TRAX_START_PARENT_POINTERS 32
#define TRAX_START_SUBTREE_IDS 33 // -1: no treelets
#define TRAX_NUM_SUBTREES 34 // 0: no treelets
#define TRAX_NUM_TMS 35
#define TRAX_PACK_SPLIT_AXIS 38 // 0: BVH nodes never pack the split axis
#define TRAX_NUM_MATLS 39

// Words 0..TRAX_HEADER_WORDS-1 are the header; the first part (the frame buffer) starts after
// it, at word 41 as in simtrax, so every part has simtrax's absolute address.
#define TRAX_HEADER_WORDS 41

#endif
