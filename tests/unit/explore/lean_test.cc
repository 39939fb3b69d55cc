// The wrist's plan for planes followed with the tool leaning out (firmware/core/explore/lean.h):
// where the tool leans and turns upright, the way round to the far side, the follow's sense,
// the lean turning with the tip and held at J4's and J6's ends; and, through the default
// arm's inverse kinematics, that the plan keeps every joint within a cycle's step.
#include "firmware/core/explore/lean.h"

#include <cmath>

#include "firmware/config/robot.h"
#include "firmware/core/controller.h"
#include "tests/support/arm_legs.h"
#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLean = 45.0 * kPi / 180.0;
const Eigen::Vector2d kCentre(0.45, 0.0);
constexpr double kZ = 0.012;
// The default arm's wrist with the tool upright on the object's arm side: J6 at -180 degrees.
const Wrist kWrist{0.0, -kPi};

LeanConfig Config() {
  LeanConfig c;
  c.lean = kLean;
  c.base_xy = Eigen::Vector2d::Zero();
  c.arc_radius = 0.090;
  c.safe_z = 0.30;
  return c;
}

// The shaft's direction (up from the tip) for a tilt on the tool pointing down.
Vec3 Shaft(const Vec3& tilt) {
  if (tilt.norm() == 0.0) return Vec3::UnitZ();
  return Eigen::AngleAxisd(tilt.norm(), tilt.normalized()) * Vec3::UnitZ();
}

// Every leaned waypoint from `first` on leans its shaft out, away from the centre (within 8
// degrees).
void ExpectLeansOut(const Lean::Ways& ways, int n, int first = 0) {
  for (int i = first; i < n; ++i) {
    const Waypoint& w = ways[static_cast<std::size_t>(i)];
    if (w.tilt.norm() == 0.0) continue;
    Vec3 out = w.position - Vec3(kCentre.x(), kCentre.y(), w.position.z());
    out.z() = 0.0;
    const Vec3 shaft = Shaft(w.tilt);
    EXPECT_NEAR(std::acos(shaft.z()), kLean, 1e-9) << "waypoint " << i;
    EXPECT_GT(Vec3(shaft.x(), shaft.y(), 0.0).normalized().dot(out.normalized()), 0.99)
        << "waypoint " << i;
  }
}

TEST(Lean, RefusesABadConfiguration) {
  Lean lean;
  LeanConfig c = Config();
  c.lean = -0.1;
  EXPECT_EQ(lean.Configure(c), Status::kInvalidArgument);
  c.lean = Lean::kMaxLean + 0.01;
  EXPECT_EQ(lean.Configure(c), Status::kInvalidArgument);
  c.lean = std::nan("");
  EXPECT_EQ(lean.Configure(c), Status::kNotFinite);
  c = Config();
  c.turn_rate = 0.0;
  EXPECT_EQ(lean.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.undercut_normal_z = 1.0;
  EXPECT_EQ(lean.Configure(c), Status::kInvalidArgument);
  EXPECT_EQ(lean.Configure(Config()), Status::kOk);
  EXPECT_TRUE(lean.enabled());
  c = Config();
  c.lean = 0.0;
  ASSERT_EQ(lean.Configure(c), Status::kOk);
  EXPECT_FALSE(lean.enabled());
}

TEST(Lean, LeansAtTheArmsSideThenGoesRoundToTheFarSideAndFollowsBack) {
  Lean lean;
  ASSERT_EQ(lean.Configure(Config()), Status::kOk);
  Lean::Ways ways;
  // Backed off from an undercut on the arm's side (the first approach's).
  const int n = lean.ToLeanedPlane(Vec3(0.41, 0.001, kZ), kCentre, kZ, 0.05, kWrist, ways);
  ASSERT_GE(n, 4);
  ASSERT_LE(n, Lean::kMaxWays);
  // Upright until the lean side, at the arc: (0.36, 0).
  int first_leaned = -1;
  for (int i = 0; i < n && first_leaned < 0; ++i)
    if (ways[static_cast<std::size_t>(i)].tilt.norm() > 0.0) first_leaned = i;
  ASSERT_GE(first_leaned, 1);
  const Waypoint& at_lean = ways[static_cast<std::size_t>(first_leaned)];
  EXPECT_NEAR(at_lean.position.x(), 0.36, 1e-9);
  EXPECT_NEAR(at_lean.position.y(), 0.0, 1e-9);
  EXPECT_TRUE(at_lean.position == ways[static_cast<std::size_t>(first_leaned - 1)].position);
  // No waypoint over safe_z: it was at the lean side already.
  for (int i = 0; i < n; ++i) EXPECT_LT(ways[static_cast<std::size_t>(i)].position.z(), 0.1);
  // Round by at most an octant at a time, anticlockwise (away from J6's end at -180 degrees),
  // to the far side, then in to 50 mm.
  for (int i = first_leaned + 1; i < n; ++i) {
    const double step =
        ways[static_cast<std::size_t>(i)].azimuth - ways[static_cast<std::size_t>(i - 1)].azimuth;
    EXPECT_GE(step, -1e-12);
    EXPECT_LE(step, kPi / 4.0 + 1e-12);
  }
  ExpectLeansOut(ways, n);
  const Waypoint& last = ways[static_cast<std::size_t>(n - 1)];
  const double far = kPi - Lean::kFarBack;
  EXPECT_NEAR(last.position.x(), 0.45 + 0.05 * std::cos(kPi + far), 1e-9);
  EXPECT_NEAR(last.position.y(), 0.05 * std::sin(kPi + far), 1e-9);
  EXPECT_NEAR(last.azimuth, far, 1e-12);
  EXPECT_TRUE(lean.leaned());
  EXPECT_EQ(lean.sense(), -1);  // back clockwise, J4 from one end of its travel to the other
  EXPECT_NEAR(lean.azimuth(), far, 1e-12);
}

TEST(Lean, AnUprightToolElsewhereGoesOverSafeZToTheLeanSide) {
  Lean lean;
  ASSERT_EQ(lean.Configure(Config()), Status::kOk);
  Lean::Ways ways;
  const int n = lean.ToLeanedPlane(Vec3(0.45, -0.05, 0.03), kCentre, 0.03, 0.05, kWrist, ways);
  ASSERT_GE(n, 4);
  // Out at its own azimuth, up, over, down to the lean side, all upright.
  EXPECT_NEAR(ways[0].position.y(), -0.09, 1e-9);
  EXPECT_TRUE(ways[0].tilt == Vec3::Zero());
  EXPECT_NEAR(ways[1].position.z(), 0.30, 1e-12);
  EXPECT_TRUE(ways[1].tilt == Vec3::Zero());
  EXPECT_NEAR(ways[2].position.x(), 0.36, 1e-9);
  EXPECT_NEAR(ways[2].position.z(), 0.30, 1e-12);
  EXPECT_TRUE(ways[3].tilt == Vec3::Zero());
  EXPECT_NEAR(ways[3].position.z(), 0.03, 1e-12);
  EXPECT_TRUE(ways[4].tilt != Vec3::Zero());
  ExpectLeansOut(ways, n);
}

// The tip round the centre from the far side (world azimuth 0) by `turn` (signed), in steps;
// the lean tracked with the wrist `wrist_of` gives for the step.
template <typename WristOf>
void Round(Lean& lean, double start, double turn, WristOf wrist_of) {
  const double r = 0.04;
  for (int i = 1; i <= 400; ++i) {
    const double a = start + static_cast<double>(i) * turn / 400.0;
    const Vec3 tip(kCentre.x() + r * std::cos(a), kCentre.y() + r * std::sin(a), kZ);
    lean.Track(tip, kCentre, wrist_of(lean.azimuth()));
  }
}

TEST(Lean, TheLeanTurnsWithTheTipAndHoldsPastTheEndOfTheCircle) {
  Lean lean;
  ASSERT_EQ(lean.Configure(Config()), Status::kOk);  // no wrist limits known
  Lean::Ways ways;
  lean.ToLeanedPlane(Vec3(0.36, 0.0, kZ), kCentre, kZ, 0.05, kWrist, ways);
  const double start = lean.azimuth();
  // Clockwise round from the far side, as the follow goes, once and more.
  double last = start;
  const double r = 0.04;
  for (int i = 1; i <= 400; ++i) {
    const double a = -static_cast<double>(i) * (2.0 * kPi + 0.5) / 400.0 - Lean::kFarBack;
    const Vec3 tip(kCentre.x() + r * std::cos(a), kCentre.y() + r * std::sin(a), kZ);
    lean.Track(tip, kCentre, kWrist);
    EXPECT_LE(lean.azimuth(), last + 1e-12);
    EXPECT_GE(lean.azimuth(), -kPi - Lean::kOverTurn - 1e-12);
    last = lean.azimuth();
  }
  EXPECT_NEAR(lean.azimuth(), -kPi - Lean::kOverTurn, 0.02);
  EXPECT_NEAR(lean.tilt().norm(), kLean, 1e-9);
  // The next leaned plane starts where this one ended and goes back anticlockwise, with no
  // way round (the first waypoint, out, keeps the lean as it was held).
  const Vec3 tip = Vec3(kCentre.x() + r, 0.0, kZ);
  const double held = lean.azimuth();
  const int n = lean.ToLeanedPlane(tip, kCentre, 0.027, 0.05, kWrist, ways);
  EXPECT_EQ(n, 4);
  EXPECT_EQ(lean.sense(), 1);
  EXPECT_NEAR(lean.azimuth(), held, 1e-12);
  ExpectLeansOut(ways, n, 1);
}

TEST(Lean, TheLeanStopsTurningNearAWristLimitUntilTheTipTurnsBack) {
  LeanConfig c = Config();
  c.wrist_limits << -200.0 * kPi / 180.0, 200.0 * kPi / 180.0, -2.0 * kPi, 2.0 * kPi;
  Lean lean;
  ASSERT_EQ(lean.Configure(c), Status::kOk);
  Lean::Ways ways;
  lean.ToLeanedPlane(Vec3(0.36, 0.0, kZ), kCentre, kZ, 0.05, kWrist, ways);
  // J6 follows the lean's azimuth from -180 degrees at the lean side (the default arm);
  // clockwise the azimuth falls, and J6 reaches its -360 at -pi.
  const auto wrist = [](double phi) { return Wrist{-phi, phi - kPi}; };
  Round(lean, -Lean::kFarBack, -2.0 * kPi, wrist);
  EXPECT_TRUE(lean.holding());
  const double held = lean.azimuth();
  EXPECT_GT(held - kPi, -2.0 * kPi + Lean::kJointMargin - 0.02);  // J6 short of its limit
  EXPECT_LT(held - kPi, -2.0 * kPi + Lean::kJointMargin + 0.02);
  // The tip turns back: the lean turns with it again once it is back before the hold.
  Round(lean, -2.0 * kPi - Lean::kFarBack, 0.6, wrist);
  EXPECT_FALSE(lean.holding());
  EXPECT_GT(lean.azimuth(), held + 0.1);
}

TEST(Lean, TurnsUprightOnlyAtTheLeanSide) {
  Lean lean;
  ASSERT_EQ(lean.Configure(Config()), Status::kOk);
  Lean::Ways ways;
  EXPECT_EQ(lean.ToUpright(Vec3(0.5, 0.0, kZ), kCentre, ways), 0);  // upright already
  lean.ToLeanedPlane(Vec3(0.36, 0.0, kZ), kCentre, kZ, 0.05, kWrist, ways);
  const int n = lean.ToUpright(Vec3(0.5, 0.0, kZ), kCentre, ways);
  ASSERT_GE(n, 3);
  for (int i = 0; i + 1 < n; ++i)
    EXPECT_TRUE(ways[static_cast<std::size_t>(i)].tilt != Vec3::Zero());
  ExpectLeansOut(ways, n, 1);  // the first, out, keeps the tool as it is
  const Waypoint& last = ways[static_cast<std::size_t>(n - 1)];
  EXPECT_TRUE(last.tilt == Vec3::Zero());
  EXPECT_NEAR(last.position.x(), 0.36, 1e-9);
  EXPECT_NEAR(last.position.y(), 0.0, 1e-9);
  EXPECT_FALSE(lean.leaned());
  EXPECT_TRUE(lean.tilt() == Vec3::Zero());
}

TEST(Lean, TheFollowsSpeedAndTheUndercutThresholdFollowTheLean) {
  Lean lean;
  ASSERT_EQ(lean.Configure(Config()), Status::kOk);
  const Vec3 tip(0.49, 0.0, kZ);
  EXPECT_EQ(lean.SpeedCap(tip, kCentre, 0.0), 0.0);    // upright: no cap
  EXPECT_NEAR(lean.undercut_normal_z(), 0.10, 1e-15);  // the upright one
  Lean::Ways ways;
  lean.ToLeanedPlane(Vec3(0.36, 0.0, kZ), kCentre, kZ, 0.05, kWrist, ways);
  EXPECT_NEAR(lean.SpeedCap(tip, kCentre, 0.0), 0.35 * 0.04 / kLean, 1e-12);
  // The force guard's turn rate, where it is slower, slows the follow with it.
  EXPECT_NEAR(lean.SpeedCap(tip, kCentre, 0.1), 0.1 * 0.04 / kLean, 1e-12);
  EXPECT_NEAR(lean.SpeedCap(tip, kCentre, 1.0), 0.35 * 0.04 / kLean, 1e-12);
  EXPECT_EQ(lean.SpeedCap(tip, kCentre, 1e-9), Lean::kLeastSpeedCap);
  EXPECT_NEAR(lean.undercut_normal_z(), std::sin(std::asin(0.10) + kLean), 1e-12);
}

// The plan through the default arm's inverse kinematics (testing::ArmLeg): no joint steps
// further in a cycle than its speed allows (the controller refuses such a step: `unreachable`).
TEST(Lean, TheDefaultArmFollowsThePlanRoundTwoPlanesAndBackUpright) {
  static Controller c;
  const config::Robot robot;
  ASSERT_EQ(c.Configure(config::ControllerConfigFor(robot, Vec3(0.45, 0.0, 0.0))), Status::kOk);
  const double max_step = robot.max_joint_speed.minCoeff() * 0.0035;
  // As a run begins: home over the first approach point, down to the first plane.
  JointVector seed;
  seed << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  Vec3 at(0.36, 0.0, 0.30), tilt = Vec3::Zero();
  JointVector q = c.JointsForTip(at, seed).value();
  EXPECT_LT(testing::ArmLeg(c, q, at, tilt, {Vec3(0.36, 0.0, kZ), Vec3::Zero(), 0.0}), max_step);
  LeanConfig lc = Config();
  const kinematics::ArmModel& arm = c.config().arm;
  lc.wrist_limits << arm.joints[3].lower, arm.joints[3].upper, arm.joints[5].lower,
      arm.joints[5].upper;
  Lean lean;
  ASSERT_EQ(lean.Configure(lc), Status::kOk);
  Lean::Ways ways;
  const double r = 0.045;
  for (int plane = 0; plane < 2; ++plane) {
    const double z = kZ + 0.015 * plane;
    const int n = lean.ToLeanedPlane(at, kCentre, z, r, {q(3), q(5)}, ways);
    for (int i = 0; i < n; ++i)
      EXPECT_LT(testing::ArmLeg(c, q, at, tilt, ways[static_cast<std::size_t>(i)]), max_step)
          << "plane " << plane << ", waypoint " << i;
    // The follow: once round and more from where the way ended, in its sense, the lean with
    // the tip.
    const double start = std::atan2(at.y() - kCentre.y(), at.x() - kCentre.x());
    for (int k = 1; k <= 720; ++k) {
      const double a = start + lean.sense() * k * (2.0 * kPi + 0.3) / 720.0;
      const Vec3 tip(kCentre.x() + r * std::cos(a), kCentre.y() + r * std::sin(a), z);
      lean.Track(tip, kCentre, {q(3), q(5)});
      EXPECT_LT(testing::ArmLeg(c, q, at, tilt, {tip, lean.tilt(), lean.azimuth()}), max_step)
          << "plane " << plane << ", follow at " << a;
    }
  }
  const int n = lean.ToUpright(at, kCentre, ways);
  for (int i = 0; i < n; ++i)
    EXPECT_LT(testing::ArmLeg(c, q, at, tilt, ways[static_cast<std::size_t>(i)]), max_step)
        << "upright, waypoint " << i;
  EXPECT_TRUE(tilt == Vec3::Zero());
}

}  // namespace
}  // namespace tactus::explore
