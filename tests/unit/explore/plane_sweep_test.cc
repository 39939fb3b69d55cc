// The plane sweep's bookkeeping: the way to the next plane, the plane's time and losses, the
// give-up counts that end the sides, the re-plans of a way that met the object.
#include "firmware/core/explore/plane_sweep.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kPi = 3.14159265358979323846;

SweepConfig Config() {
  SweepConfig c;
  c.centre_guess = Eigen::Vector2d(0.45, 0.0);
  c.search_radius = 0.090;
  c.start_azimuth = kPi;
  c.clearance = 0.008;
  c.max_plane_s = 10.0;
  c.max_losses_per_plane = 3;
  c.max_transit_replans = 2;
  return c;
}

// A contour of radius r round `centre` on the sweep's current plane, closed.
void Contour(PlaneSweep& s, const Eigen::Vector2d& centre, double z, double r) {
  for (int i = 0; i < 36; ++i) {
    const double a = i * 2.0 * kPi / 36.0;
    const Vec3 point(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a), z);
    const Vec3 tip(centre.x() + (r + 0.01) * std::cos(a), centre.y() + (r + 0.01) * std::sin(a), z);
    s.planner().AddContact(point, tip);
  }
  ASSERT_EQ(s.planner().Close(), Status::kOk);
}

}  // namespace

TEST(PlaneSweep, TheFirstWayGoesOutToTheSearchRadiusAndDownToTheFirstPlane) {
  PlaneSweep s;
  ASSERT_EQ(s.Configure(Config()), Status::kOk);
  PlaneSweep::Waypoints way;
  // From over the centre: out along the first approach's azimuth.
  ASSERT_TRUE(s.Next(Vec3(0.45, 0.0, 0.30), way));
  EXPECT_LT((way[0] - Vec3(0.36, 0.0, 0.30)).norm(), 1e-12);
  EXPECT_LT((way[1] - Vec3(0.36, 0.0, 0.012)).norm(), 1e-12);
  EXPECT_LT((way[2] - Vec3(0.36, 0.0, 0.012)).norm(), 1e-12);
  EXPECT_NEAR(s.planner().current_z(), 0.012, 1e-12);
}

TEST(PlaneSweep, TheNextWayStartsOutFromTheTipAndRisesWideOnceAfterAnOverhang) {
  PlaneSweep s;
  ASSERT_EQ(s.Configure(Config()), Status::kOk);
  PlaneSweep::Waypoints way;
  ASSERT_TRUE(s.Next(Vec3(0.45, 0.0, 0.30), way));
  const Eigen::Vector2d centre(0.46, 0.01);
  Contour(s, centre, 0.012, 0.030);
  // The tip ends the plane at +y of the contour: out from the contour's centroid towards it,
  // at the contour's tip radius plus the clearance.
  const Vec3 tip(0.46, 0.01 + 0.040, 0.012);
  ASSERT_TRUE(s.Next(tip, way));
  EXPECT_NEAR((way[2].head<2>() - centre).norm(), 0.040 + 0.008, 1e-9);
  EXPECT_NEAR(way[2].y() - centre.y(), 0.048, 1e-9);
  EXPECT_NEAR(way[0].z(), tip.z(), 1e-12);
  EXPECT_GT(way[1].z(), tip.z());
  // After something stuck out: the way goes out to the search radius, and only once.
  s.RiseWide();
  ASSERT_TRUE(s.Next(tip, way));
  EXPECT_NEAR((way[0].head<2>() - centre).norm(), 0.090, 1e-9);
  ASSERT_TRUE(s.Next(tip, way));
  EXPECT_NEAR((way[0].head<2>() - centre).norm(), 0.048, 1e-9);
}

TEST(PlaneSweep, APlanesTimeAndLossesStartAgainWithTheNextPlane) {
  PlaneSweep s;
  ASSERT_EQ(s.Configure(Config()), Status::kOk);
  PlaneSweep::Waypoints way;
  ASSERT_TRUE(s.Next(Vec3(0.45, 0.0, 0.30), way));
  for (int i = 0; i < 99; ++i) EXPECT_FALSE(s.Tick(0.1));
  EXPECT_TRUE(s.Tick(0.2));  // past 10 s
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(s.CountLoss());
  EXPECT_TRUE(s.CountLoss());  // the fourth, past 3
  ASSERT_TRUE(s.Next(Vec3(0.36, 0.0, 0.012), way));
  EXPECT_FALSE(s.Tick(0.2));
  EXPECT_FALSE(s.CountLoss());
}

TEST(PlaneSweep, GivingUpPastTheLimitsEndsTheSides) {
  PlaneSweep s;
  SweepConfig config = Config();
  config.planes.max_step = 0.005;  // room for 41 planes under max_z
  ASSERT_EQ(s.Configure(config), Status::kOk);
  PlaneSweep::Waypoints way;
  // Each plane followed part of the way round (three contacts: it closes as it is left), so
  // that the sweep goes on up.
  const auto leave_after_an_arc = [&s, &way](bool out_of_reach) {
    EXPECT_TRUE(s.Next(Vec3(0.36, 0.0, 0.012), way));
    const double z = s.planner().current_z();
    for (int k = 0; k < 3; ++k) {
      const Vec3 point(0.45 - 0.03 * std::cos(0.2 * k), 0.03 * std::sin(0.2 * k), z);
      s.planner().AddContact(point, point + Vec3(-0.01, 0.0, 0.0));
    }
    if (out_of_reach) s.MarkUnreachable();
    return s.GiveUp(!out_of_reach);
  };
  for (int i = 0; i < PlaneSweep::kMaxGivenUp; ++i) EXPECT_FALSE(leave_after_an_arc(false));
  EXPECT_TRUE(leave_after_an_arc(false));
  EXPECT_EQ(s.given_up(), PlaneSweep::kMaxGivenUp + 1);
  // Out of reach: not given up, counted apart, until there are too many.
  s.Start();
  for (int i = 0; i < PlaneSweep::kMaxUnreachablePlanes; ++i)
    EXPECT_FALSE(leave_after_an_arc(true));
  EXPECT_TRUE(leave_after_an_arc(true));
  EXPECT_EQ(s.given_up(), 0);
  EXPECT_EQ(s.unreachable(), PlaneSweep::kMaxUnreachablePlanes + 1);
}

TEST(PlaneSweep, AWayThatMetTheObjectIsPlannedAgainTwiceAPlane) {
  PlaneSweep s;
  ASSERT_EQ(s.Configure(Config()), Status::kOk);
  EXPECT_TRUE(s.Replan());
  EXPECT_TRUE(s.Replan());
  EXPECT_FALSE(s.Replan());
  s.Arrived();
  EXPECT_TRUE(s.Replan());
}

// After a back-off on the sides: a search from here when the surface was nearer than planned;
// else the next way rises wide, and the plane is planned again (its way met the object, twice
// a plane), left as out of reach (the shaft, an undercut) or given up.
TEST(PlaneSweep, WhatABackOffLeadsTo) {
  using From = PlaneSweep::BackedOffFrom;
  using Then = PlaneSweep::AfterBackOff;
  PlaneSweep s;
  ASSERT_EQ(s.Configure(Config()), Status::kOk);
  PlaneSweep::Waypoints way;
  ASSERT_TRUE(s.Next(Vec3(0.45, 0.0, 0.30), way));
  Contour(s, Eigen::Vector2d(0.45, 0.0), 0.012, 0.030);
  const Vec3 tip(0.45, 0.040, 0.012);
  EXPECT_TRUE(s.BackedOff(From::kSearchHere, true) == Then::kSearchHere);
  ASSERT_TRUE(s.Next(tip, way));
  EXPECT_NEAR((way[0].head<2>() - Eigen::Vector2d(0.45, 0.0)).norm(), 0.048, 1e-9);  // not wide
  EXPECT_TRUE(s.BackedOff(From::kWay, false) == Then::kReplan);
  EXPECT_TRUE(s.BackedOff(From::kWay, false) == Then::kReplan);
  EXPECT_TRUE(s.BackedOff(From::kWay, false) == Then::kGiveUp);  // the third
  ASSERT_TRUE(s.Next(tip, way));
  EXPECT_NEAR((way[0].head<2>() - Eigen::Vector2d(0.45, 0.0)).norm(), 0.090, 1e-9);  // wide
  EXPECT_EQ(s.unreachable(), 0);
  EXPECT_TRUE(s.BackedOff(From::kPlane, true) == Then::kUnreachable);
  EXPECT_EQ(s.unreachable(), 1);
  EXPECT_TRUE(s.BackedOff(From::kPlane, false) == Then::kGiveUp);
}

TEST(PlaneSweep, OutwardIsFromThePlanesOwnContactsOnceItHasThree) {
  PlaneSweep s;
  ASSERT_EQ(s.Configure(Config()), Status::kOk);
  PlaneSweep::Waypoints way;
  ASSERT_TRUE(s.Next(Vec3(0.45, 0.0, 0.30), way));
  const Vec3 tip(0.45, 0.05, 0.012);
  EXPECT_LT((s.Outward(tip) - Vec3::UnitY()).norm(), 1e-12);  // from the guess
  for (int i = 0; i < 3; ++i) s.planner().AddContact(Vec3(0.50, 0.04, 0.012), tip);
  // From their centroid, (0.50, 0.04).
  EXPECT_LT((s.Outward(tip) - Vec3(-0.05, 0.01, 0.0).normalized()).norm(), 1e-12);
}

TEST(PlaneSweep, RefusesABadConfiguration) {
  PlaneSweep s;
  SweepConfig c = Config();
  c.search_radius = 0.0;
  EXPECT_EQ(s.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.max_plane_s = std::nan("");
  EXPECT_EQ(s.Configure(c), Status::kNotFinite);
  c = Config();
  c.max_losses_per_plane = 0;
  EXPECT_EQ(s.Configure(c), Status::kInvalidArgument);
}

}  // namespace tactus::explore
