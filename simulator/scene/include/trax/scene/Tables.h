// Constant tables simtrax puts in global memory: Perlin's permutation and a
// Hammersley set.
#pragma once

#include <array>
#include <cstdint>

namespace trax::scene {

// Ken Perlin's reference permutation of 0..255 (simtrax stores it twice, 512
// words).
const std::array<int32_t, 256> &perlinPermutation();

// simtrax's 512-float Hammersley table: 64 points of 8 dimensions, point i =
// (i/64, then Faure-scrambled radical inverses of i in bases 2, 3, 5, 7, 11,
// 13, 17), each value rounded to 6 significant digits as simtrax's table
// literally spells them.
const std::array<float, 512> &hammersleyTable();

// The Faure digit permutation for `base` and the scrambled radical inverse
// built on it (exposed so that tests can check the table against an independent
// computation).
double faureRadicalInverse(unsigned index, unsigned base);

} // namespace trax::scene
