// The few host-runtime symbols the intersection headers reach (global memory
// and invsqrt), defined here so the unit tests run the headers without
// libtrax_host's main(): the tests point `memory` at a scene image they built.
#include "trax/intrinsics.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace trax::host {
uint32_t *memory = nullptr;
uint32_t memoryWords = 0;

void fault(const char *what, int64_t address) {
  std::fprintf(stderr, "fault: %s at word %lld\n", what,
               static_cast<long long>(address));
  std::abort();
}

// Correctly rounded, as trax-sim's frsqrt.
float rsqrt(float x) {
  return static_cast<float>(1.0 / std::sqrt(static_cast<double>(x)));
}
} // namespace trax::host
