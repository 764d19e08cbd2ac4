// The time-left estimate every long run prints (output/progress.hpp).
#include "flail/output/progress.hpp"

#include <gtest/gtest.h>

TEST(Progress, TheTimeLeftIsTheRateSoFarCarriedToTheEnd) {
  // 30 s for a quarter of the run: 90 s to go; nothing done yet: unknown ("?"); past the end: 0.
  EXPECT_DOUBLE_EQ(flail::io::time_left(30.0, 0.25), 90.0);
  EXPECT_DOUBLE_EQ(flail::io::time_left(12.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(flail::io::time_left(12.0, 1.5), 0.0);
  EXPECT_LT(flail::io::time_left(12.0, 0.0), 0.0);
  EXPECT_EQ(flail::io::format_duration(flail::io::time_left(12.0, 0.0)), "?");
  EXPECT_EQ(flail::io::format_duration(flail::io::time_left(30.0, 0.25)), "1m30s");
  EXPECT_EQ(flail::io::format_duration(flail::io::time_left(600.0, 0.1)), "1h30m");
}
