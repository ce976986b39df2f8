// The progress bar of long cycle-level runs (trax-sim draws it on stderr only
// when that is a terminal: tests/timing/cli-test.sh checks nothing is drawn on
// a file): simulated cycles, instructions, host speed and the time left.
#include "trax/timing/Progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>

namespace trax::timing {
namespace {

std::string contents(std::FILE *f) {
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;)
    s += static_cast<char>(c);
  return s;
}

TEST(ProgressBar, ShowsCyclesInstructionsAndTimeLeft) {
  std::FILE *f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressBar bar(f);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  bar.update(123456, 2500000, 0.25);
  const std::string drawn = contents(f);
  // Redrawn in place: carriage return first, clear to the end of line last.
  EXPECT_EQ(drawn.rfind("\r[######..................]  25% 123456 cycles, "
                        "2.5 M instructions, ",
                        0),
            0u)
      << drawn;
  // A quarter done: an estimate of three times the elapsed time is left.
  EXPECT_NE(drawn.find(" M/s, about "), std::string::npos) << drawn;
  EXPECT_EQ(drawn.substr(drawn.size() - 10), " s left\x1b[K") << drawn;
  bar.finish();
  EXPECT_EQ(contents(f).substr(drawn.size()), "\r\x1b[K"); // line cleared
  std::fclose(f);
}

TEST(ProgressBar, NoEstimateWithoutAFraction) {
  std::FILE *f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressBar bar(f);
  bar.update(99, 1000, 0);
  const std::string drawn = contents(f);
  EXPECT_NE(drawn.find("[........................]   0% 99 cycles"),
            std::string::npos)
      << drawn;
  EXPECT_EQ(drawn.find("left"), std::string::npos) << drawn;
  std::fclose(f);
}

TEST(ProgressBar, NothingDrawnNothingCleared) {
  std::FILE *f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(f);
    bar.finish();
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

} // namespace
} // namespace trax::timing
