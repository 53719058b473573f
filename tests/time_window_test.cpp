// The last span_s seconds of samples (engine/time_window.h).
#include "engine/time_window.h"

#include <gtest/gtest.h>

namespace scout {
namespace {

struct Sample {
  double t_s;
  int k;
};

TEST(TimeWindow, KeepsTheLastSpanAndDropsWhatIsOlder) {
  TimeWindow<Sample> w(0.0105);  // 10.5 ms
  for (int k = 0; k <= 100; ++k) w.push({k * 0.001, k});
  // t = 0.090 .. 0.100 s: the samples no older than 10.5 ms before the newest.
  ASSERT_FALSE(w.empty());
  EXPECT_EQ(w.samples().back().k, 100);
  EXPECT_EQ(w.samples().front().k, 90);
  EXPECT_EQ(w.samples().size(), 11u);
}

TEST(TimeWindow, ItsSizeStaysBoundedHoweverManySamplesArrive) {
  TimeWindow<Sample> w(1.0005);
  size_t most = 0;
  for (int k = 0; k < 200000; ++k) {
    w.push({k * 0.001, k});
    most = std::max(most, w.samples().size());
  }
  EXPECT_EQ(most, 1001u);  // 1 s at 1 kHz, both ends included
}

}  // namespace
}  // namespace scout
