// SPDX-License-Identifier: MIT
// The analysis panel's histogram of signed distances: every finite value in one bin, the
// plane's own bin in the middle, the sides where the signs put them.
#include "histogram_widget.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "support/gui_test_support.h"

namespace hx::gui {
namespace {

TEST(HistogramWidget, CountsEveryFiniteValueOnItsSide) {
  REQUIRE_DISPLAY();
  testing::application();
  HistogramWidget histogram;
  histogram.setValues({0.0, 0.01, -0.01, 2.5, -2.5, -3.0, std::nan(""), INFINITY});
  const std::vector<int>& counts = histogram.counts();
  ASSERT_EQ(counts.size() % 2, 1u) << "an odd number of bins: one is centred on the plane";
  const std::size_t middle = counts.size() / 2;
  EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), 0), 6) << "NaN and infinity are left out";
  EXPECT_EQ(counts[middle], 3) << "0 and +-0.01 mm lie on the plane's bin";
  EXPECT_EQ(std::accumulate(counts.begin(), counts.begin() + static_cast<long>(middle), 0), 2) << "below";
  EXPECT_EQ(std::accumulate(counts.begin() + static_cast<long>(middle) + 1, counts.end(), 0), 1) << "above";
  EXPECT_EQ(counts.front(), 1) << "the range reaches the largest distance (3 mm)";
  histogram.setValues({});
  EXPECT_EQ(std::accumulate(histogram.counts().begin(), histogram.counts().end(), 0), 0);
}

}  // namespace
}  // namespace hx::gui
