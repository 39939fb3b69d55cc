// The report's plots (host/report/svg_plot.h): a long series is cut down for drawing by each
// bin's lowest and highest sample, so a one-sample force peak is drawn at its true height
// (taking every n-th sample, as before, missed it: issue 26).
#include "host/report/svg_plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tactus::host::report {
namespace {

TEST(SvgPlot, DecimationKeepsEveryBinsLowestAndHighestSample) {
  // 100,000 samples of a slow wave with one sample-wide spike and one dip.
  const std::size_t n = 100000;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 0.0035 * static_cast<double>(i);
    y[i] = 1.5 + 0.2 * std::sin(1e-3 * static_cast<double>(i));
  }
  y[54321] = 9.3;
  y[777] = -0.4;
  std::vector<double> dx, dy;
  MinMaxDecimate(x, y, 1500, dx, dy);
  EXPECT_LE(dx.size(), 3000u);
  EXPECT_GE(dx.size(), 2900u);
  EXPECT_EQ(*std::max_element(dy.begin(), dy.end()), 9.3);
  EXPECT_EQ(*std::min_element(dy.begin(), dy.end()), -0.4);
  // The spike at its own time, and the points in time order.
  const auto peak = std::max_element(dy.begin(), dy.end()) - dy.begin();
  EXPECT_EQ(dx[static_cast<std::size_t>(peak)], x[54321]);
  EXPECT_TRUE(std::is_sorted(dx.begin(), dx.end()));
  // Every n-th sample (the old decimation) misses it.
  double every_nth = 0.0;
  for (std::size_t i = 0; i < n; i += n / 3000) every_nth = std::max(every_nth, y[i]);
  EXPECT_LT(every_nth, 2.0);
}

TEST(SvgPlot, AShortSeriesIsKeptWhole) {
  const std::vector<double> x{0.0, 1.0, 2.0}, y{3.0, 1.0, 2.0};
  std::vector<double> dx, dy;
  MinMaxDecimate(x, y, 1500, dx, dy);
  EXPECT_EQ(dx, x);
  EXPECT_EQ(dy, y);
  MinMaxDecimate({}, {}, 10, dx, dy);
  EXPECT_TRUE(dx.empty());
}

}  // namespace
}  // namespace tactus::host::report
