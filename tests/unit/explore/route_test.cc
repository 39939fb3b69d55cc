// The plane sweep's ways (firmware/core/explore/route.h): the first approach, the way to the
// next plane upright and leaning out, a leaned tool turned upright before an upright leg,
// the top points and the way up at the end; which legs run capped; and the lean's azimuth the
// transit hands back to the wrist's plan as it heads for each waypoint.
#include "firmware/core/explore/route.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSafeZ = 0.30;
constexpr double kZ = 0.012;
const Eigen::Vector2d kCentre(0.45, 0.0);
// The default arm's wrist with the tool upright on the object's arm side: J6 at -180 degrees.
const Wrist kWrist{0.0, -kPi};

RouteConfig Config(double lean_deg = 0.0) {
  RouteConfig c;
  c.safe_z = kSafeZ;
  c.lean.lean = lean_deg * kPi / 180.0;
  c.lean.arc_radius = 0.090;
  c.lean.safe_z = kSafeZ;
  return c;
}

SweepConfig Sweep(bool lean) {
  SweepConfig c;
  c.centre_guess = kCentre;
  c.search_radius = 0.090;
  c.start_azimuth = kPi;
  c.lean = lean;
  return c;
}

NearZone Zone() { return {kCentre, 0.090, kSafeZ}; }

// Runs the transit through its waypoints as the explorer does (every one reached at rest,
// the tool turned), the route handing each waypoint's lean back to the wrist's plan: true
// once it arrives.
bool Arrive(Route& route, Transit& transit) {
  transit.Begin(false);
  for (int i = 0; i < 4 * Transit::kMaxWaypoints; ++i) {
    route.Adopt(transit);
    if (transit.Update(transit.Target(), transit.TargetTilt(), true, false, 0.0) ==
        Transit::Progress::kArrived)
      return true;
  }
  return false;
}

// The waypoint i of `transit` (Transit keeps them in order; Target() is the current one).
struct Leg {
  Vec3 position;
  Vec3 tilt;
  bool capped;
};
Leg LegOf(Transit& transit, int i) {
  transit.Begin(false);
  for (int k = 0; k < i; ++k)
    transit.Update(transit.Target(), transit.TargetTilt(), true, false, 0.0);
  return {transit.Target(), transit.TargetTilt(), transit.capped()};
}

// A top probe of the centre alone over a top plane at 100 mm (centroid 0.45, 0.02 m), the
// tip at 50 mm: false if it would not configure.
bool BeginCentreProbe(TopProbe& probe) {
  TopProbeConfig pc;
  pc.points = 1;
  if (probe.Configure(pc) != Status::kOk) return false;
  PlaneSummary top;
  top.z = 0.10;
  top.centroid = Eigen::Vector2d(0.45, 0.02);
  top.radius = 0.03;
  probe.Begin(top, 0.0, 0.05);
  return true;
}

}  // namespace

TEST(Route, RefusesABadConfiguration) {
  Route route;
  RouteConfig c = Config();
  c.safe_z = std::nan("");
  EXPECT_EQ(route.Configure(c), Status::kNotFinite);
  c = Config();
  c.lean.lean = -0.1;
  EXPECT_EQ(route.Configure(c), Status::kInvalidArgument);
  EXPECT_EQ(route.Configure(Config()), Status::kOk);
}

TEST(Route, TheFirstApproachRisesGoesOverAndComesDownAtTheStart) {
  Route route;
  ASSERT_EQ(route.Configure(Config()), Status::kOk);
  Transit transit;
  const Eigen::Vector2d start(0.36, 0.0);
  route.FirstApproach(Vec3(0.30, 0.10, 0.20), start, kZ, Zone(), transit);
  ASSERT_EQ(transit.count(), 3);
  EXPECT_TRUE(LegOf(transit, 0).position == Vec3(0.30, 0.10, kSafeZ));
  EXPECT_TRUE(LegOf(transit, 1).position == Vec3(0.36, 0.0, kSafeZ));
  EXPECT_TRUE(LegOf(transit, 2).position == Vec3(0.36, 0.0, kZ));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(LegOf(transit, i).tilt == Vec3::Zero());
  // A tip above safe_z stays there for the move over.
  route.FirstApproach(Vec3(0.30, 0.10, 0.35), start, kZ, Zone(), transit);
  EXPECT_NEAR(LegOf(transit, 0).position.z(), 0.35, 1e-15);
}

TEST(Route, ALegRunsCappedWhenItEndsNearThePlaneOrLeavesItDownwards) {
  Route route;
  ASSERT_EQ(route.Configure(Config()), Status::kOk);
  PlaneSweep sweep;
  ASSERT_EQ(sweep.Configure(Sweep(false)), Status::kOk);
  sweep.Start();
  ASSERT_TRUE(sweep.NextPlane());
  Transit transit;
  // From inside the zone: out to the search radius at this height, down, in.
  const Vec3 tip(0.40, 0.0, 0.10);
  route.ToPlane(tip, kCentre, sweep, kWrist, Zone(), transit);
  PlaneSweep::Waypoints way;
  sweep.WayFrom(tip, way);
  ASSERT_EQ(transit.count(), 3);
  for (int i = 0; i < 3; ++i) {
    const Leg leg = LegOf(transit, i);
    EXPECT_TRUE(leg.position == way[static_cast<std::size_t>(i)]) << "waypoint " << i;
    EXPECT_TRUE(leg.tilt == Vec3::Zero()) << "waypoint " << i;
    const Vec3& from = i == 0 ? tip : way[static_cast<std::size_t>(i - 1)];
    EXPECT_EQ(leg.capped,
              Zone().Near(leg.position) || (Zone().Near(from) && leg.position.z() < kSafeZ - 1e-3))
        << "waypoint " << i;
  }
  // The way out from inside the zone runs capped; from over safe_z nothing does until a leg
  // ends near the plane.
  EXPECT_TRUE(LegOf(transit, 0).capped);
  route.ToPlane(Vec3(0.45, 0.0, kSafeZ + 0.01), kCentre, sweep, kWrist, Zone(), transit);
  EXPECT_FALSE(LegOf(transit, 0).capped);
}

TEST(Route, ALeanedToolTurnsUprightRoundThePlaneItLeavesThenGoesOverSafeZToTheFarSide) {
  Route route;
  ASSERT_EQ(route.Configure(Config(45.0)), Status::kOk);
  PlaneSweep sweep;
  ASSERT_EQ(sweep.Configure(Sweep(true)), Status::kOk);
  sweep.Start();
  ASSERT_TRUE(sweep.NextPlane());
  Transit transit;
  // The plane tried again leaning out, from the arm's side where the upright tool backed off.
  route.ToLeanedPlane(Vec3(0.37, 0.0, kZ), sweep, kWrist, Zone(), transit);
  ASSERT_GE(transit.count(), 4);
  ASSERT_TRUE(Arrive(route, transit));
  ASSERT_TRUE(route.lean().leaned());
  // The lean's azimuth is the last waypoint's: the far side less kFarBack.
  EXPECT_NEAR(std::abs(route.lean().azimuth()), kPi - Lean::kFarBack, 1e-12);
  const Vec3 end = transit.Last();

  // The next plane, upright: round to the lean side leaned, upright there, up to safe_z, over
  // to the far side, then the sweep's own way from there.
  ASSERT_TRUE(sweep.NextPlane());
  ASSERT_FALSE(sweep.leaned());
  route.ToPlane(end, kCentre, sweep, kWrist, Zone(), transit);
  const int n = transit.count();
  ASSERT_GE(n, 6);
  int upright = -1;  // the first upright waypoint
  for (int i = 0; i < n && upright < 0; ++i)
    if (LegOf(transit, i).tilt == Vec3::Zero()) upright = i;
  ASSERT_GE(upright, 1);
  const Leg at_side = LegOf(transit, upright);
  EXPECT_NEAR(at_side.position.x(), 0.36, 1e-9);  // the lean side, at the arc
  EXPECT_NEAR(at_side.position.y(), 0.0, 1e-9);
  EXPECT_TRUE(LegOf(transit, upright - 1).position == at_side.position);  // turned there
  const Leg up = LegOf(transit, upright + 1);
  EXPECT_TRUE(up.position == Vec3(at_side.position.x(), at_side.position.y(), kSafeZ));
  const Leg far = LegOf(transit, upright + 2);
  EXPECT_NEAR(far.position.x(), 0.54, 1e-9);
  EXPECT_NEAR(far.position.z(), kSafeZ, 1e-12);
  PlaneSweep::Waypoints way;
  sweep.WayFrom(far.position, way);
  ASSERT_EQ(n, upright + 3 + 3);
  for (int i = 0; i < 3; ++i) {
    const Leg leg = LegOf(transit, upright + 3 + i);
    EXPECT_TRUE(leg.position == way[static_cast<std::size_t>(i)]) << "waypoint " << i;
    EXPECT_TRUE(leg.tilt == Vec3::Zero()) << "waypoint " << i;
  }
  ASSERT_TRUE(Arrive(route, transit));
  EXPECT_FALSE(route.lean().leaned());
  EXPECT_TRUE(route.lean().tilt() == Vec3::Zero());
}

TEST(Route, TopPointsAreReachedAtTheProbesHeightAndTheLastWayGoesUp) {
  Route route;
  ASSERT_EQ(route.Configure(Config()), Status::kOk);
  TopProbe probe;
  ASSERT_TRUE(BeginCentreProbe(probe));
  Transit transit;
  const Vec3 tip(0.50, 0.0, 0.05);
  ASSERT_TRUE(route.ToTopPoint(tip, kCentre, probe, Zone(), transit));
  ASSERT_EQ(transit.count(), 2);
  EXPECT_TRUE(LegOf(transit, 0).position == Vec3(0.50, 0.0, probe.z()));  // up first
  EXPECT_TRUE(LegOf(transit, 1).position == Vec3(0.45, 0.02, probe.z()));
  // No point left: up to safe_z where the tip is.
  const Vec3 over(0.45, 0.02, 0.08);
  EXPECT_FALSE(route.ToTopPoint(over, kCentre, probe, Zone(), transit));
  ASSERT_EQ(transit.count(), 2);
  EXPECT_TRUE(LegOf(transit, 0).position == Vec3(0.45, 0.02, probe.z()));
  EXPECT_TRUE(LegOf(transit, 1).position == Vec3(0.45, 0.02, kSafeZ));
  // The run's end with nothing to probe: straight up.
  route.Up(over, kCentre, Zone(), transit);
  ASSERT_EQ(transit.count(), 1);
  EXPECT_TRUE(LegOf(transit, 0).position == Vec3(0.45, 0.02, kSafeZ));
}

// Under an overhang (a mushroom's cap over the plane the tool leaves), a rise where the tool
// stands runs into it again: a wide rise goes out first, horizontally from the centre to the
// radius where the envelope ends, at the height the tool is at, and rises there.
TEST(Route, AWideRiseGoesOutToItsRadiusBeforeItRises) {
  Route route;
  ASSERT_EQ(route.Configure(Config()), Status::kOk);
  const WideRise wide{kCentre, 0.090, Eigen::Vector2d(-1.0, 0.0)};
  Transit transit;
  const Vec3 under(0.48, 0.04, 0.05);  // 50 mm from the centre, 5 cm up
  route.Up(under, kCentre, Zone(), transit, wide);
  ASSERT_EQ(transit.count(), 2);
  const Vec3 out = LegOf(transit, 0).position;
  EXPECT_NEAR((out.head<2>() - kCentre).norm(), 0.090, 1e-12);
  EXPECT_NEAR(out.z(), under.z(), 1e-15);  // horizontal
  // Along the way from the centre to the tool: out, not round.
  const Eigen::Vector2d way = (under.head<2>() - kCentre).normalized();
  EXPECT_NEAR((out.head<2>() - kCentre).normalized().dot(way), 1.0, 1e-12);
  EXPECT_TRUE(LegOf(transit, 1).position == Vec3(out.x(), out.y(), kSafeZ));
  EXPECT_TRUE(LegOf(transit, 0).capped);  // near the object

  // The top probe's way: out, up to its height there, then in over the point.
  TopProbe probe;
  ASSERT_TRUE(BeginCentreProbe(probe));
  ASSERT_TRUE(route.ToTopPoint(under, kCentre, probe, Zone(), transit, wide));
  ASSERT_EQ(transit.count(), 3);
  EXPECT_TRUE(LegOf(transit, 0).position == out);
  EXPECT_TRUE(LegOf(transit, 1).position == Vec3(out.x(), out.y(), probe.z()));
  EXPECT_TRUE(LegOf(transit, 2).position == Vec3(0.45, 0.02, probe.z()));

  // A tool out there already rises where it is; one on the centre goes out the fallback's way.
  const Vec3 beyond(0.45 + 0.095, 0.0, 0.05);
  route.Up(beyond, kCentre, Zone(), transit, wide);
  ASSERT_EQ(transit.count(), 1);
  EXPECT_TRUE(LegOf(transit, 0).position == Vec3(beyond.x(), beyond.y(), kSafeZ));
  route.Up(Vec3(0.45, 0.0, 0.05), kCentre, Zone(), transit, wide);
  ASSERT_EQ(transit.count(), 2);
  EXPECT_NEAR(LegOf(transit, 0).position.x(), 0.45 - 0.090, 1e-12);
  EXPECT_NEAR(LegOf(transit, 0).position.y(), 0.0, 1e-12);
}

}  // namespace tactus::explore
