// The tool's pose: the tip and the tilt, each jerk-limited, arriving together.
#include "firmware/core/motion/pose_generator.h"

#include <cmath>
#include <limits>

#include "tests/support/test.h"

namespace tactus::motion {
namespace {

constexpr double kDt = 0.0035;
const Limits kTip{0.08, 0.8, 100.0};
const Limits kTilt{0.5, 2.0, 20.0};

PoseGenerator Make() {
  PoseGenerator g;
  EXPECT_EQ(g.SetLimits(kTip, kTilt), Status::kOk);
  return g;
}

PoseStep ToPose(PoseGenerator& g, const PoseState& s, const Vec3& tip, const Vec3& tilt) {
  PoseStep step;
  g.ToPose(s, tip, tilt, kDt, step);
  return step;
}
PoseStep ToVelocity(PoseGenerator& g, const PoseState& s, const Vec3& v, const Vec3& tilt) {
  PoseStep step;
  g.ToVelocity(s, v, tilt, kDt, step);
  return step;
}

bool AtRest(const MotionState<3>& s, const Vec3& target, double tolerance) {
  return (s.position - target).norm() <= tolerance && s.velocity.norm() <= tolerance;
}

// Cycles until both parts are at rest on their targets (or `limit`).
int CyclesToArrive(PoseGenerator& g, PoseState& s, const Vec3& tip, const Vec3& tilt, int limit,
                   int& tip_cycle, int& tilt_cycle) {
  tip_cycle = tilt_cycle = -1;
  for (int cycle = 1; cycle <= limit; ++cycle) {
    s = ToPose(g, s, tip, tilt).next;
    if (tip_cycle < 0 && AtRest(s.tip, tip, 1e-9)) tip_cycle = cycle;
    if (tilt_cycle < 0 && AtRest(s.tilt, tilt, 1e-9)) tilt_cycle = cycle;
    if (tip_cycle >= 0 && tilt_cycle >= 0) return cycle;
  }
  return -1;
}

}  // namespace

// The plane sweep's upright tool: with the tilt at rest on its target the tip moves exactly
// as a 3-DoF generator moves it, bit for bit, through position and velocity moves.
TEST(PoseGenerator, AnUnchangedTiltLeavesTheTipExactlyItsOwnGenerators) {
  PoseGenerator g = Make();
  TrajectoryGenerator<3> alone;
  std::array<Limits, 3> limits;
  limits.fill(kTip);
  ASSERT_EQ(alone.SetLimits(limits), Status::kOk);
  PoseState s;
  s.tilt.position = Vec3(0.1, -0.2, 0.0);  // held: at rest on its target
  MotionState<3> t;
  const Vec3 targets[] = {Vec3(0.05, 0.0, 0.02), Vec3(-0.03, 0.04, 0.0)};
  for (int leg = 0; leg < 2; ++leg) {
    for (int cycle = 0; cycle < 200; ++cycle) {
      const PoseStep step = ToPose(g, s, targets[leg], s.tilt.position);
      const MotionStep<3> expected = alone.ToPosition(t, targets[leg], kDt);
      ASSERT_TRUE((step.next.tip.position.array() == expected.next.position.array()).all());
      ASSERT_TRUE((step.next.tip.velocity.array() == expected.next.velocity.array()).all());
      EXPECT_TRUE((step.next.tilt.position.array() == s.tilt.position.array()).all());
      s = step.next;
      t = expected.next;
    }
  }
  for (int cycle = 0; cycle < 50; ++cycle) {
    const Vec3 v(0.01, 0.0, -0.005);
    const PoseStep step = ToVelocity(g, s, v, s.tilt.position);
    const MotionStep<3> expected = alone.ToVelocity(t, v, kDt);
    ASSERT_TRUE((step.next.tip.position.array() == expected.next.position.array()).all());
    s = step.next;
    t = expected.next;
  }
}

// A move and a turn planned together arrive on the same cycle, whichever is the longer.
TEST(PoseGenerator, AMoveAndATurnArriveTogether) {
  struct Case {
    Vec3 tip, tilt;
  } cases[] = {
      {Vec3(0.10, 0.0, 0.0), Vec3(0.0, 0.2, 0.0)},   // the move is the longer
      {Vec3(0.005, 0.0, 0.0), Vec3(0.0, 0.9, 0.0)},  // the turn is the longer
      {Vec3(0.03, -0.02, 0.01), Vec3(0.3, -0.4, 0.0)},
  };
  for (const Case& c : cases) {
    PoseGenerator g = Make();
    PoseState s;
    int tip_cycle = 0, tilt_cycle = 0;
    ASSERT_GT(CyclesToArrive(g, s, c.tip, c.tilt, 5000, tip_cycle, tilt_cycle), 0);
    EXPECT_LE(std::abs(tip_cycle - tilt_cycle), 1);
  }
}

// Only the tilt changes: the tip stays where it is (the tool turns about the tip centre), and
// the turn keeps within its limits.
TEST(PoseGenerator, ATurnAloneLeavesTheTipStillWithinItsLimits) {
  PoseGenerator g = Make();
  PoseState s;
  s.tip.position = Vec3(0.45, 0.0, 0.05);
  const Vec3 tilt(0.0, -1.0471975511965976, 0.0);  // 60 degrees
  double worst_v = 0.0, worst_a = 0.0;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    s = ToPose(g, s, s.tip.position, tilt).next;
    EXPECT_TRUE((s.tip.position.array() == Vec3(0.45, 0.0, 0.05).array()).all());
    worst_v = std::fmax(worst_v, s.tilt.velocity.cwiseAbs().maxCoeff());
    worst_a = std::fmax(worst_a, s.tilt.acceleration.cwiseAbs().maxCoeff());
  }
  EXPECT_TRUE(AtRest(s.tilt, tilt, 1e-9));
  EXPECT_LE(worst_v, kTilt.velocity * (1.0 + 1e-9));
  EXPECT_LE(worst_a, kTilt.acceleration * (1.0 + 1e-9));
}

// The force guard's turn cap (SetTurnCap): the tilt's rate stays within it on a turn with a
// move (which waits for the slower turn) and on a turn while the tip slides; 0 lifts it.
TEST(PoseGenerator, ATurnCapBoundsTheTiltsRateAndTheMoveWaitsForIt) {
  const Vec3 tilt(0.3, -0.4, 0.0);
  const Vec3 tip(0.005, 0.0, 0.0);
  PoseGenerator free = Make();
  PoseState s;
  int tip_cycle = 0, tilt_cycle = 0;
  const int uncapped = CyclesToArrive(free, s, tip, tilt, 5000, tip_cycle, tilt_cycle);
  for (const bool sliding : {false, true}) {
    PoseGenerator g = Make();
    g.SetTurnCap(0.1);
    PoseState c;
    double worst = 0.0;
    int cycles = 0;
    for (; cycles < 5000 && !AtRest(c.tilt, tilt, 1e-12); ++cycles) {
      c = sliding ? ToVelocity(g, c, Vec3(0.01, 0.0, 0.0), tilt).next
                  : ToPose(g, c, tip, tilt).next;
      worst = std::fmax(worst, c.tilt.velocity.norm());
    }
    EXPECT_LE(worst, 0.1 * (1.0 + 1e-9)) << sliding;
    EXPECT_GT(worst, 0.099) << sliding;
    // 0.5 rad at 0.1 rad/s: about 5 s, where the uncapped turn takes about 1.5.
    EXPECT_GT(cycles * kDt, 5.0) << sliding;
    EXPECT_LT(uncapped * kDt, 2.0);
    if (!sliding) {
      EXPECT_TRUE(AtRest(c.tip, tip, 1e-9));  // arrived together
    }
  }
  PoseGenerator lifted = Make();
  lifted.SetTurnCap(0.1);
  lifted.SetTurnCap(0.0);
  PoseState l;
  EXPECT_EQ(CyclesToArrive(lifted, l, tip, tilt, 5000, tip_cycle, tilt_cycle), uncapped);
}

// The controller leaves the turn cap as it is while the tilt rests on its target (it reads no
// cap then): a tilt exactly at rest there steps the same under any cap, and only then.
TEST(PoseGenerator, ATiltAtRestOnItsTargetReadsNoTurnCap) {
  const Vec3 tilt(0.2, 0.0, 0.0);
  PoseState s;
  s.tilt.position = tilt;
  EXPECT_TRUE(PoseGenerator::TiltAtRest(s, tilt));
  EXPECT_FALSE(PoseGenerator::TiltAtRest(s, Vec3(0.2, 1e-15, 0.0)));
  PoseState moving = s;
  moving.tilt.velocity.x() = 1e-12;
  EXPECT_FALSE(PoseGenerator::TiltAtRest(moving, tilt));
  PoseGenerator capped = Make(), free = Make();
  capped.SetTurnCap(1e-6);
  // A move to a pose synchronises the tip with the turn: a cap read here would stretch it.
  PoseState a = s, b = s;
  const Vec3 tip(0.005, 0.0, 0.0);
  for (int i = 0; i < 200; ++i) {
    const PoseStep sa = ToPose(capped, a, tip, tilt), sb = ToPose(free, b, tip, tilt);
    a = sa.next;
    b = sb.next;
    ASSERT_TRUE(PoseGenerator::TiltAtRest(a, tilt)) << i;
    ASSERT_EQ(a.tip.position, b.tip.position) << i;
    ASSERT_EQ(a.tip.velocity, b.tip.velocity) << i;
    ASSERT_EQ(sa.remaining_s, sb.remaining_s) << i;
  }
  // Off its target, the same cap binds.
  const PoseState turned = ToPose(capped, s, Vec3::Zero(), Vec3::Zero()).next;
  EXPECT_LE(turned.tilt.velocity.norm(), 1e-6 * (1.0 + 1e-9));
}

// A tilt target that moves every cycle while the tip slides (a follow's lean turning with the
// surface): the tilt tracks it, and a brake stops both.
TEST(PoseGenerator, TheTiltTracksAMovingTargetAndABrakeStopsBoth) {
  PoseGenerator g = Make();
  PoseState s;
  for (int cycle = 0; cycle < 3000; ++cycle) {
    const double az = 0.3 * cycle * kDt;  // 0.3 rad/s round the vertical
    const Vec3 tilt = 0.5 * Vec3(-std::sin(az), std::cos(az), 0.0);
    s = ToVelocity(g, s, Vec3(0.02, 0.0, 0.0), tilt).next;
  }
  const double az = 0.3 * 3000 * kDt;
  EXPECT_LT((s.tilt.position - 0.5 * Vec3(-std::sin(az), std::cos(az), 0.0)).norm(), 0.05);
  for (int cycle = 0; cycle < 400; ++cycle) {
    PoseStep step;
    g.Brake(s, kDt, step);
    s = step.next;
  }
  EXPECT_LT(s.tip.velocity.norm(), 1e-12);
  EXPECT_LT(s.tilt.velocity.norm(), 1e-12);
}

TEST(PoseGenerator, BadInputBrakesAndNeverGivesNaN) {
  PoseGenerator g = Make();
  EXPECT_EQ(g.SetLimits(Limits{0.0, 1.0, 1.0}, kTilt), Status::kInvalidArgument);
  PoseState s;
  s.tip.velocity = Vec3(0.02, 0.0, 0.0);
  s.tilt.velocity = Vec3(0.0, 0.1, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const PoseStep a = ToPose(g, s, Vec3::Zero(), Vec3(nan, 0.0, 0.0));
  EXPECT_EQ(a.status, Status::kNotFinite);
  EXPECT_TRUE(a.braking);
  EXPECT_TRUE(a.next.AllFinite());
  const PoseStep b = ToVelocity(g, s, Vec3(nan, 0.0, 0.0), Vec3::Zero());
  EXPECT_EQ(b.status, Status::kNotFinite);
  EXPECT_TRUE(b.next.AllFinite());
}

}  // namespace tactus::motion
