#include "trax/timing/Progress.h"

#include <string>

namespace trax::timing {

ProgressBar::ProgressBar(std::FILE *out)
    : out_(out), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(uint64_t cycle, uint64_t instructions,
                         double fractionDone) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  constexpr int Width = 24;
  const int filled = static_cast<int>(fractionDone * Width + 0.5);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(Width, '.');
  char eta[48] = "";
  if (fractionDone > 0.001 && fractionDone < 1)
    std::snprintf(eta, sizeof eta, ", about %.0f s left",
                  elapsed * (1 - fractionDone) / fractionDone);
  std::fprintf(
      out_, "\r[%s] %3.0f%% %llu cycles, %.1f M instructions, %.1f M/s%s\x1b[K",
      bar.c_str(), 100 * fractionDone, (unsigned long long)cycle,
      instructions / 1e6, elapsed > 0 ? instructions / elapsed / 1e6 : 0.0,
      eta);
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_)
    std::fprintf(out_, "\r\x1b[K");
  std::fflush(out_);
  drawn_ = false;
}

} // namespace trax::timing
