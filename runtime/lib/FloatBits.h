// The bit-level view of a binary32 float that the runtime's math files share:
// its bits, a float from bits, NaN, infinity. No header of the C or C++ library
// (the same files build natively for --host and the runtime tests).
#pragma once

namespace trax::floatbits {

inline unsigned bitsOf(float x) { return __builtin_bit_cast(unsigned, x); }
inline float floatOf(unsigned b) { return __builtin_bit_cast(float, b); }
inline bool isNaN(float x) { return x != x; }
constexpr float floatInfinity = __builtin_inff();
constexpr float quietNaN = __builtin_nanf("");

} // namespace trax::floatbits
