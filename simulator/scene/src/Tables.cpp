#include "trax/scene/Tables.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace trax::scene {

const std::array<int32_t, 256> &perlinPermutation() {
  static const std::array<int32_t, 256> table = {
      151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,
      225, 140, 36,  103, 30,  69,  142, 8,   99,  37,  240, 21,  10,  23,  190,
      6,   148, 247, 120, 234, 75,  0,   26,  197, 62,  94,  252, 219, 203, 117,
      35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174, 20,  125, 136,
      171, 168, 68,  175, 74,  165, 71,  134, 139, 48,  27,  166, 77,  146, 158,
      231, 83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,  55,  46,
      245, 40,  244, 102, 143, 54,  65,  25,  63,  161, 1,   216, 80,  73,  209,
      76,  132, 187, 208, 89,  18,  169, 200, 196, 135, 130, 116, 188, 159, 86,
      164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250, 124, 123, 5,
      202, 38,  147, 118, 126, 255, 82,  85,  212, 207, 206, 59,  227, 47,  16,
      58,  17,  182, 189, 28,  42,  223, 183, 170, 213, 119, 248, 152, 2,   44,
      154, 163, 70,  221, 153, 101, 155, 167, 43,  172, 9,   129, 22,  39,  253,
      19,  98,  108, 110, 79,  113, 224, 232, 178, 185, 112, 104, 218, 246, 97,
      228, 251, 34,  242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,  51,
      145, 235, 249, 14,  239, 107, 49,  192, 214, 31,  181, 199, 106, 157, 184,
      84,  204, 176, 115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,
      222, 114, 67,  29,  24,  72,  243, 141, 128, 195, 78,  66,  215, 61,  156,
      180};
  return table;
}

namespace {

// Faure's permutations: sigma_2 = (0 1); for even b, (2 sigma_{b/2}, 2
// sigma_{b/2} + 1); for odd b = 2c + 1, sigma_{b-1} with every value >= c
// raised by one and c put in the middle.
std::vector<unsigned> faurePermutation(unsigned base) {
  if (base == 2)
    return {0, 1};
  if (base % 2 == 0) {
    std::vector<unsigned> half = faurePermutation(base / 2), result;
    for (unsigned v : half)
      result.push_back(2 * v);
    for (unsigned v : half)
      result.push_back(2 * v + 1);
    return result;
  }
  unsigned c = (base - 1) / 2;
  std::vector<unsigned> result = faurePermutation(base - 1);
  for (unsigned &v : result)
    if (v >= c)
      ++v;
  result.insert(result.begin() + c, c);
  return result;
}

} // namespace

double faureRadicalInverse(unsigned index, unsigned base) {
  std::vector<unsigned> sigma = faurePermutation(base);
  double result = 0, scale = 1.0 / base;
  for (; index > 0; index /= base, scale /= base)
    result += sigma[index % base] * scale;
  return result;
}

const std::array<float, 512> &hammersleyTable() {
  static const std::array<float, 512> table = [] {
    static constexpr unsigned bases[7] = {2, 3, 5, 7, 11, 13, 17};
    std::array<float, 512> t{};
    for (unsigned i = 0; i < 64; ++i)
      for (unsigned d = 0; d < 8; ++d) {
        double value = d == 0 ? i / 64.0 : faureRadicalInverse(i, bases[d - 1]);
        // simtrax's table is printed with %g; reproduce that rounding, then the
        // compiler's decimal-to-float conversion.
        char text[32];
        std::snprintf(text, sizeof text, "%g", value);
        t[i * 8 + d] = std::strtof(text, nullptr);
      }
    return t;
  }();
  return table;
}

} // namespace trax::scene
