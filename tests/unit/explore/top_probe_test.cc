// The top probe's plan (firmware/core/explore/top_probe.h): the centre and a ring at half the
// last contour's radius, from above the highest plane, never below the floor; the centre
// alone over a small contour.
#include "firmware/core/explore/top_probe.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

TopProbeConfig Config() {
  TopProbeConfig c;
  c.points = 5;
  c.tip_radius = 0.010;
  c.floor_z = 0.011;
  return c;
}

PlaneSummary Top(double z, double radius) {
  PlaneSummary p;
  p.z = z;
  p.centroid = Eigen::Vector2d(0.45, 0.02);
  p.radius = radius;
  return p;
}

TEST(TopProbe, RefusesABadConfiguration) {
  TopProbe t;
  TopProbeConfig c = Config();
  c.points = 0;
  EXPECT_EQ(t.Configure(c), Status::kInvalidArgument);
  c.points = TopProbe::kMaxPoints + 1;
  EXPECT_EQ(t.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.floor_z = std::nan("");
  EXPECT_EQ(t.Configure(c), Status::kNotFinite);
  EXPECT_EQ(t.Configure(Config()), Status::kOk);
}

TEST(TopProbe, TouchesTheCentreThenARingAtHalfTheContoursRadius) {
  TopProbe t;
  ASSERT_EQ(t.Configure(Config()), Status::kOk);
  t.Begin(Top(0.10, 0.03), 0.0, 0.05);
  // Above the top plane's tip underside by the clearance.
  EXPECT_NEAR(t.z(), 0.10 + 0.010 + TopProbe::kClearance, 1e-12);
  EXPECT_NEAR(t.travel(), t.z() - (0.10 - 0.010), 1e-12);
  Eigen::Vector2d xy;
  ASSERT_TRUE(t.Next(xy));
  EXPECT_NEAR((xy - Eigen::Vector2d(0.45, 0.02)).norm(), 0.0, 1e-12);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(t.Next(xy));
    EXPECT_NEAR((xy - Eigen::Vector2d(0.45, 0.02)).norm(), 0.015, 1e-12);
    sum += xy - Eigen::Vector2d(0.45, 0.02);
  }
  EXPECT_LT(sum.norm(), 1e-12);  // evenly round
  EXPECT_FALSE(t.Next(xy));
  EXPECT_FALSE(t.Next(xy));
}

TEST(TopProbe, ASmallContourGetsTheCentreAlone) {
  TopProbe t;
  ASSERT_EQ(t.Configure(Config()), Status::kOk);
  t.Begin(Top(0.10, 0.003), 0.0, 0.05);
  Eigen::Vector2d xy;
  EXPECT_TRUE(t.Next(xy));
  EXPECT_FALSE(t.Next(xy));
}

TEST(TopProbe, StartsAboveAnEmptyPlaneAndTheTipAndStopsAtTheFloor) {
  TopProbe t;
  ASSERT_EQ(t.Configure(Config()), Status::kOk);
  // A plane found empty higher up (it rode onto a face that looks up): above that one.
  t.Begin(Top(0.10, 0.03), 0.12, 0.05);
  EXPECT_NEAR(t.z(), 0.12 + 0.010 + TopProbe::kClearance, 1e-12);
  // The tip already higher: no lower than the tip.
  t.Begin(Top(0.10, 0.03), 0.0, 0.30);
  EXPECT_NEAR(t.z(), 0.30 + TopProbe::kClearance, 1e-12);
  // A low top (a ring lying flat): the touch goes no lower than the floor.
  t.Begin(Top(0.015, 0.03), 0.0, 0.05);
  EXPECT_NEAR(t.z() - t.travel(), 0.011, 1e-12);
}

}  // namespace
}  // namespace tactus::explore
