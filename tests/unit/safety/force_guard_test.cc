// The force guard: its stop distance and speed are each other's inverse, a motion is slowed
// by the force and the stiffness it may meet, backing out of a contact is not, the table is
// never reached, and space outside the object's envelope is free.
#include "firmware/core/safety/force_guard.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::safety {
namespace {

ForceGuardConfig Config() {
  ForceGuardConfig c;
  c.stop_force_n = 4.0;
  c.max_stiffness_n_per_m = 10000.0;
  c.latency_s = 0.0155;
  c.deceleration = 0.8;
  c.jerk = 100.0;
  c.floor_z = 0.011;
  return c;
}

// With the object's envelope: a cylinder about (0.45, 0) of `radius`, up to `top` (m).
ForceGuardConfig WithEnvelope(double radius, double top) {
  ForceGuardConfig c = Config();
  c.envelope_centre = Eigen::Vector2d(0.45, 0.0);
  c.envelope_radius = radius;
  c.envelope_top = top;
  c.tip_radius = 0.010;
  return c;
}

ForceGuard Guard(const ForceGuardConfig& c = Config()) {
  ForceGuard g;
  EXPECT_EQ(g.Configure(c), Status::kOk);
  return g;
}

TEST(ForceGuard, StopSpeedAndStopDistanceAreInverse) {
  const ForceGuard g = Guard();
  for (double d : {1e-5, 1e-4, 4e-4, 1e-3, 5e-3, 0.05}) {
    EXPECT_NEAR(g.StopDistance(g.StopSpeed(d)), d, 1e-12);
  }
  EXPECT_EQ(g.StopSpeed(0.0), 0.0);
  EXPECT_EQ(g.StopSpeed(-1.0), 0.0);
  // At 35 mm/s: 15.5 ms of latency, then v^2 / 2A + v A / 2J.
  const double v = 0.035;
  EXPECT_NEAR(g.StopDistance(v), 0.0155 * v + v * v / 1.6 + v * 0.004, 1e-15);
}

TEST(ForceGuard, AccelerationThatOutlastsTheLatencyAddsToIt) {
  ForceGuardConfig c = Config();
  c.latency_s = 0.002;  // A / J = 8 ms: 6 ms more before the brake bites
  const ForceGuard g = Guard(c);
  EXPECT_NEAR(g.StopDistance(0.01), 0.008 * 0.01 + 1e-4 / 1.6 + 0.01 * 0.004, 1e-15);
}

TEST(ForceGuard, PlansWithTheStiffestContactUntilOneIsMeasured) {
  const ForceGuard g = Guard();
  EXPECT_EQ(g.PlanningStiffness(0.0), 10000.0);
  EXPECT_NEAR(g.PlanningStiffness(2000.0), 2200.0, 1e-9);
  EXPECT_EQ(g.PlanningStiffness(50000.0), 10000.0);
}

TEST(ForceGuard, PlansForTwoContactsWhereTheTipAndTheShaftMayMeetTogether) {
  // Two contacts that begin together press back as one of their summed stiffness would: the
  // stiffness planned for one, bound and margin included, times two (not bound again).
  const ForceGuard g = Guard();
  EXPECT_EQ(g.PlanningStiffness(0.0, true), 20000.0);
  EXPECT_NEAR(g.PlanningStiffness(2000.0, true), 4400.0, 1e-9);
  EXPECT_EQ(g.PlanningStiffness(50000.0, true), 20000.0);
  EXPECT_EQ(g.PlanningStiffness(2000.0, false), g.PlanningStiffness(2000.0));
}

// A contact of stiffness k met head on at the allowed speed adds at most the budget.
TEST(ForceGuard, AMotionIntoTheUnknownStopsBelowTheStopForce) {
  const ForceGuard g = Guard();
  const Vec3 tip(0.45, 0.0, 0.05);
  for (double k : {1000.0, 2200.0, 10000.0}) {
    const Vec3 v = g.LimitVelocity(Vec3(0.08, 0.0, 0.0), Vec3::Zero(), tip, k);
    EXPECT_NEAR(k * g.StopDistance(v.norm()), 4.0, 1e-9);
    EXPECT_NEAR(v.y(), 0.0, 1e-15);  // the direction is kept
  }
  // A slow target is left as it is.
  const Vec3 slow(0.003, 0.0, 0.0);
  EXPECT_TRUE((g.LimitVelocity(slow, Vec3::Zero(), tip, 2200.0) - slow).norm() < 1e-15);
}

TEST(ForceGuard, PressingInLeavesOnlyTheForceStillToAdd) {
  const ForceGuard g = Guard();
  const Vec3 tip(0.45, 0.0, 0.05);
  const Vec3 force(1.5, 0.0, 0.0);  // the surface pushes the tip along +x
  const double k = 2200.0;
  // Straight in (-x): the budget is 4 - 1.5 N.
  const Vec3 in = g.LimitVelocity(Vec3(-0.05, 0.0, 0.0), force, tip, k);
  EXPECT_NEAR(k * g.StopDistance(in.norm()), 2.5, 1e-9);
  // Along the surface (y): R / F_s = (16 - 2.25) / 4 N, whatever the new surface's tilt.
  const Vec3 along = g.LimitVelocity(Vec3(0.0, 0.08, 0.0), force, tip, k);
  EXPECT_NEAR(k * g.StopDistance(along.norm()), (16.0 - 2.25) / 4.0, 1e-9);
  // At and above the stop force nothing but backing out moves.
  EXPECT_EQ(g.LimitVelocity(Vec3(0.0, 0.02, 0.0), Vec3(4.5, 0.0, 0.0), tip, k).norm(), 0.0);
  const Vec3 out = g.LimitVelocity(Vec3(0.01, 0.0, 0.0), Vec3(4.5, 0.0, 0.0), tip, k);
  EXPECT_NEAR(out.x(), 0.01, 1e-15);
  // Backing out at up to 45 degrees from the force leaves too; further round, it does not.
  const Vec3 slant(0.01, 0.009, 0.0);
  EXPECT_TRUE((g.LimitVelocity(slant, Vec3(4.5, 0.0, 0.0), tip, k) - slant).norm() < 1e-15);
  EXPECT_NEAR(g.LimitVelocity(Vec3(0.01, 0.011, 0.0), Vec3(4.5, 0.0, 0.0), tip, k).y(), 0.0, 1e-15);
}

TEST(ForceGuard, BackingOutCountsThePresentForceDownToHalfTheStopForce) {
  // A contact that does not fall as the tip backs out of it (a shaft dragging on an edge)
  // adds to whatever the motion meets: straight out, the new contact may add 4 - 1.5 N; from
  // above the stop force, half the stop force, so that a back-off still moves.
  const ForceGuard g = Guard();
  const Vec3 tip(0.45, 0.0, 0.05);
  const double k = 2200.0;
  const Vec3 out = g.LimitVelocity(Vec3(0.08, 0.0, 0.0), Vec3(1.5, 0.0, 0.0), tip, k);
  EXPECT_NEAR(k * g.StopDistance(out.norm()), 2.5, 1e-9);
  EXPECT_NEAR(g.LineSpeedCap(Vec3(1.0, 0.0, 0.0), Vec3(1.5, 0.0, 0.0), tip, k), out.norm(), 1e-12);
  const Vec3 wedged = g.LimitVelocity(Vec3(0.08, 0.0, 0.0), Vec3(6.0, 0.0, 0.0), tip, k);
  EXPECT_NEAR(k * g.StopDistance(wedged.norm()), 2.0, 1e-9);
  EXPECT_GT(wedged.x(), 0.0);
}

// The worst sum over every orientation of the surface met, searched by brute force, is the
// stop force: the budget is neither too small nor too large.
TEST(ForceGuard, TheBudgetIsTheWorstCaseOverTheSurfaceMet) {
  const ForceGuard g = Guard();
  const Vec3 tip(0.45, 0.0, 0.05);
  const double k = 3000.0, fc = 1.5;
  const Vec3 force(fc, 0.0, 0.0);
  for (double alpha : {0.0, 0.4, 0.9, 1.3, 1.5707963267948966}) {
    const Vec3 dir(-std::cos(alpha), std::sin(alpha), 0.0);  // alpha from straight in
    const double speed = g.LimitVelocity(0.2 * dir, force, tip, k).norm();
    double worst = 0.0;
    for (int i = 0; i <= 360; ++i) {
      for (int j = -90; j <= 90; j += 2) {
        const double az = i * 3.14159265358979323846 / 180.0,
                     el = j * 3.14159265358979323846 / 180.0;
        const Vec3 m(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        const double approach = -dir.dot(m) * speed;  // m is the new surface's push
        if (approach <= 0.0) continue;
        worst = std::fmax(worst, (force + k * g.StopDistance(approach) * m).norm());
      }
    }
    EXPECT_LE(worst, 4.0 + 1e-9);
    EXPECT_GT(worst, 3.9);
  }
}

TEST(ForceGuard, NeverGoesBelowTheFloorAndSlowsDownTowardsIt) {
  const ForceGuard g = Guard();
  const Vec3 low(0.45, 0.0, 0.012);  // a millimetre above the floor
  const Vec3 v = g.LimitVelocity(Vec3(0.0, 0.0, -0.05), Vec3::Zero(), low, 2200.0);
  EXPECT_NEAR(g.StopDistance(-v.z()), 0.001, 1e-12);
  EXPECT_EQ(
      g.LimitVelocity(Vec3(0.0, 0.0, -0.05), Vec3::Zero(), Vec3(0.45, 0.0, 0.011), 2200.0).z(),
      0.0);
  EXPECT_NEAR(g.ClampTarget(Vec3(0.4, 0.1, 0.0)).z(), 0.011, 1e-15);
  EXPECT_NEAR(g.ClampTarget(Vec3(0.4, 0.1, 0.2)).z(), 0.2, 1e-15);
  // Upwards is never slowed by it.
  const Vec3 up = g.LimitVelocity(Vec3(0.0, 0.0, 0.01), Vec3::Zero(), low, 2200.0);
  EXPECT_NEAR(up.z(), 0.01, 1e-15);
}

TEST(ForceGuard, OutsideTheEnvelopeAMotionThatCanStopFirstIsFree) {
  const ForceGuard g = Guard(WithEnvelope(0.078, 0.288));
  const double k = 10000.0;
  // Straight down at the search radius (90 mm): parallel to the envelope, never nearer.
  const Vec3 descent(0.36, 0.0, 0.2);
  EXPECT_NEAR(g.LimitVelocity(Vec3(0.0, 0.0, -0.08), Vec3::Zero(), descent, k).z(), -0.08, 1e-15);
  EXPECT_NEAR(g.LineSpeedCap(Vec3(0.0, 0.0, -1.0), Vec3::Zero(), descent, k), 1e9, 1.0);
  // Towards the object from 50 mm out: fast until the stop would reach the envelope.
  const Vec3 far(0.45 - 0.078 - 0.010 - 0.050, 0.0, 0.05);
  EXPECT_NEAR(g.LimitVelocity(Vec3(0.08, 0.0, 0.0), Vec3::Zero(), far, k).x(), 0.08, 1e-15);
  const Vec3 v = g.LimitVelocity(Vec3(1.0, 0.0, 0.0), Vec3::Zero(), far, k);
  EXPECT_NEAR(g.StopDistance(v.norm()), 0.050, 1e-9);
  // Inside it: the contact rule.
  const Vec3 near(0.40, 0.0, 0.05);
  const Vec3 w = g.LimitVelocity(Vec3(0.08, 0.0, 0.0), Vec3::Zero(), near, k);
  EXPECT_NEAR(k * g.StopDistance(w.norm()), 4.0, 1e-9);
  // Over the top.
  const Vec3 over(0.45, 0.0, 0.30 + 0.02);
  EXPECT_NEAR(g.LimitVelocity(Vec3(0.08, 0.0, 0.0), Vec3::Zero(), over, k).x(), 0.08, 1e-15);
}

TEST(ForceGuard, AStraightMoveIsCappedByItsWorstPart) {
  const ForceGuard g = Guard();
  const Vec3 tip(0.45, 0.0, 0.05);
  const double k = 2200.0;
  const Vec3 force(1.5, 0.0, 0.0);
  const Vec3 dir = Vec3(-1.0, 1.0, 0.0).normalized();
  const double cap = g.LineSpeedCap(dir, force, tip, k);
  EXPECT_NEAR(cap, g.LimitVelocity(cap * 10.0 * dir, force, tip, k).norm(), 1e-12);
  EXPECT_TRUE(g.Stoppable(0.999 * cap * dir, force, tip, k));
  EXPECT_FALSE(g.Stoppable(1.01 * cap * dir, force, tip, k));
  EXPECT_EQ(g.LineSpeedCap(Vec3::Zero(), force, tip, k), 0.0);
}

// The tool turning about its tip centre: the sensor's end, a shaft length away, stops within
// what a contact there may add to the present force, whatever its direction.
TEST(ForceGuard, ATurnStopsWithinTheForceLeftAtTheShaftsEnd) {
  ForceGuardConfig c = Config();
  c.turn_deceleration = 8.0;
  c.turn_jerk = 1000.0;
  c.shaft_length = 0.1;
  const ForceGuard g = Guard(c);
  // 15.5 ms of latency (A / J = 8 ms is within it), then w^2 / 2A + w A / 2J.
  EXPECT_NEAR(g.TurnStopAngle(0.2), 0.0155 * 0.2 + 0.04 / 16.0 + 0.2 * 0.004, 1e-15);
  for (double k : {1500.0, 8000.0}) {
    for (double f : {0.0, 1.5, 3.0}) {
      const double w = g.TurnRateCap(Vec3(f, 0.0, 0.0), k, 0.0);
      EXPECT_NEAR(k * 0.1 * g.TurnStopAngle(w), 4.0 - f, 1e-9) << k << " " << f;
    }
  }
  // The stiffer the contact, the slower; at or above the stop force, no turn at all.
  EXPECT_LT(g.TurnRateCap(Vec3::Zero(), 8000.0, 0.0), g.TurnRateCap(Vec3::Zero(), 1500.0, 0.0));
  EXPECT_EQ(g.TurnRateCap(Vec3(0.0, 4.0, 0.0), 8000.0, 0.0), 0.0);
  EXPECT_EQ(g.TurnRateCap(Vec3(0.0, 0.0, 6.0), 8000.0, 0.0), 0.0);
  // Clear of the envelope by 5 mm, the end may turn through 5 mm before it can meet anything.
  const double free = g.TurnRateCap(Vec3(0.0, 0.0, 6.0), 8000.0, 0.005);
  EXPECT_NEAR(0.1 * g.TurnStopAngle(free), 0.005, 1e-12);
}

TEST(ForceGuard, TheToolsClearanceBoundsEveryPointOfItFromBelow) {
  const ForceGuardConfig c = WithEnvelope(0.08, 0.20);
  const ForceGuard g = Guard(c);
  // Above the top: the lower end's height.
  EXPECT_NEAR(g.ToolClearance(Vec3(0.45, 0.0, 0.25), Vec3(0.45, 0.0, 0.35)), 0.04, 1e-12);
  // Beside it, leaning away: the tip's distance; leaning across the axis: inside.
  EXPECT_NEAR(g.ToolClearance(Vec3(0.55, 0.0, 0.05), Vec3(0.62, 0.0, 0.12)), 0.01, 1e-12);
  EXPECT_LT(g.ToolClearance(Vec3(0.55, 0.0, 0.05), Vec3(0.40, 0.0, 0.12)), 0.0);
  // A shaft that passes the envelope's side nearer than either end: the nearest point counts.
  EXPECT_NEAR(g.ToolClearance(Vec3(0.55, -0.1, 0.05), Vec3(0.55, 0.1, 0.05)), 0.01, 1e-12);
  // Sampled along the segment, no point is nearer than the bound says.
  const Vec3 a(0.56, -0.05, 0.15), b(0.50, 0.09, 0.28);
  const double bound = g.ToolClearance(a, b);
  for (int i = 0; i <= 100; ++i) {
    const Vec3 p = a + (b - a) * (i / 100.0);
    const double out = (p.head<2>() - c.envelope_centre).norm() - c.envelope_radius;
    EXPECT_GE(std::fmax(out, p.z() - c.envelope_top) - c.tip_radius, bound - 1e-12);
  }
  // No envelope: nothing is known to be clear.
  EXPECT_EQ(Guard().ToolClearance(Vec3(0.45, 0.0, 0.25), Vec3(0.45, 0.0, 0.35)), 0.0);
}

TEST(ForceGuard, RefusesABadConfiguration) {
  ForceGuard g;
  ForceGuardConfig c = Config();
  c.stop_force_n = 0.0;
  EXPECT_EQ(g.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.stiffness_margin = 0.9;
  EXPECT_EQ(g.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.latency_s = std::nan("");
  EXPECT_EQ(g.Configure(c), Status::kNotFinite);
  c = Config();
  c.envelope_radius = -0.01;
  EXPECT_EQ(g.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.shaft_length = 0.0;
  EXPECT_EQ(g.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.turn_jerk = std::nan("");
  EXPECT_EQ(g.Configure(c), Status::kNotFinite);
}

}  // namespace
}  // namespace tactus::safety
