// The intersection and offset formulas a program uses, chosen at compile time,
// so that one source renders with the robust routines (the default) or the
// textbook ones and the accuracy sweep can measure the difference
// (docs/accuracy.md):
//   -DTRAX_RT_VARIANT=robust|textbook  ray/sphere, ray/box, ray/triangle, BVH
//   -DTRAX_RT_OFFSET=ulp|epsilon       secondary-ray origins: ulp-based
//                                      (trax/rt/offset.hpp) or origin +
//                                      epsilon * n (trax/rt/textbook.hpp)
// Programs call trax::rt::selected::intersectSphere, ...::Bvh,
// ...::offsetRayOrigin and so on.
#pragma once

#include "trax/rt/box.hpp"
#include "trax/rt/bvh.hpp"
#include "trax/rt/offset.hpp"
#include "trax/rt/sphere.hpp"
#include "trax/rt/textbook.hpp"
#include "trax/rt/triangle.hpp"

// Each value maps to a number (0 for an unknown value) by token pasting.
#define TRAX_RT_VARIANT_robust 1
#define TRAX_RT_VARIANT_textbook 2
#define TRAX_RT_OFFSET_ulp 1
#define TRAX_RT_OFFSET_epsilon 2
#define TRAX_RT_PASTE_(a, b) a##b
#define TRAX_RT_PASTE(a, b) TRAX_RT_PASTE_(a, b)

#ifndef TRAX_RT_VARIANT
#define TRAX_RT_VARIANT robust
#endif
#ifndef TRAX_RT_OFFSET
#define TRAX_RT_OFFSET ulp
#endif
#define TRAX_RT_VARIANT_ID TRAX_RT_PASTE(TRAX_RT_VARIANT_, TRAX_RT_VARIANT)
#define TRAX_RT_OFFSET_ID TRAX_RT_PASTE(TRAX_RT_OFFSET_, TRAX_RT_OFFSET)

#if TRAX_RT_VARIANT_ID != 1 && TRAX_RT_VARIANT_ID != 2
#error "TRAX_RT_VARIANT must be robust or textbook"
#endif
#if TRAX_RT_OFFSET_ID != 1 && TRAX_RT_OFFSET_ID != 2
#error "TRAX_RT_OFFSET must be ulp or epsilon"
#endif

namespace trax::rt::selected {

#if TRAX_RT_VARIANT_ID == 2
namespace formulas = rt::textbook;
inline constexpr bool textbookIntersection = true;
#else
namespace formulas = rt;
inline constexpr bool textbookIntersection = false;
#endif
using formulas::BoxRay;
using formulas::Bvh;
using formulas::intersectBox;
using formulas::intersectSphere;
using formulas::intersectSphereRoots;
using formulas::intersectTriangle;
using formulas::intersectTrianglePermuted;
using formulas::TriangleRay;

#if TRAX_RT_OFFSET_ID == 2
using rt::textbook::offsetRayOrigin;
inline constexpr bool epsilonOffset = true;
#else
using rt::offsetRayOrigin;
inline constexpr bool epsilonOffset = false;
#endif

} // namespace trax::rt::selected
