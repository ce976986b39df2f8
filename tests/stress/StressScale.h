// TRAX_STRESS_SCALE (default 1.0) scales every stress test's ray count, so an
// instrumented (sanitizer) run can do fewer.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace trax::stress {

inline double stressScale() {
  const char *text = std::getenv("TRAX_STRESS_SCALE");
  if (!text || !*text)
    return 1.0;
  char *end = nullptr;
  double scale = std::strtod(text, &end);
  if (*end != '\0' || !(scale > 0 && scale < 1e6)) {
    std::fprintf(stderr, "TRAX_STRESS_SCALE=%s: not a number in (0, 1e6)\n",
                 text);
    std::exit(2);
  }
  return scale;
}

// `count` scaled, at least `minimum` so that every test still probes something.
inline int scaled(int count, int minimum = 100) {
  return std::max(minimum, static_cast<int>(count * stressScale()));
}

} // namespace trax::stress
