// The press (firmware/core/explore/press.h): on to the setpoint, the stiffness fitted from
// the force against the travel (and against the cosine between the press and the normal);
// lost, held, on a face that looks up, or past any surface; and the pool of a run's presses.
#include "firmware/core/explore/press.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kDt = 0.0035;  // s, the explorer's cycle

PressConfig Config() {
  PressConfig c;
  c.speed = 0.003;
  c.force_setpoint_n = 1.5;
  c.max_travel = 0.006;
  c.filter_time_constant_s = 0.0;
  c.top_face_normal_z = 0.85;
  return c;
}

// A flat wall at x = wall whose outward normal is -x (the tip presses along +x), of stiffness
// k: the force grows with the tip's travel past the wall.
struct Wall {
  double x = 0.010;
  double k = 2000.0;
  Vec3 normal = Vec3(1.0, 0.0, 0.0);  // the tip's outward normal at the contact
  ExplorerInputs Sense(const Vec3& tip) const {
    ExplorerInputs in;
    in.dt = kDt;
    in.tip = tip;
    const double depth = tip.x() - x;
    in.in_contact = depth > 0.0;
    in.contact_status = in.in_contact ? Status::kOk : Status::kForceTooSmall;
    in.normal_force = in.in_contact ? k * depth : 0.0;
    in.force = -in.normal_force * normal;
    in.tip_normal = normal;
    return in;
  }
};

// Presses into `wall` from just short of it; the progress that ended the press.
Press::Progress PressOn(Press& p, const Wall& wall, Vec3& tip, int cycles = 10000) {
  for (int i = 0; i < cycles; ++i) {
    const Press::Progress progress = p.Update(wall.Sense(tip));
    if (progress != Press::Progress::kPressing) return progress;
    tip += p.Velocity() * kDt;
  }
  return Press::Progress::kPressing;
}

TEST(Press, RefusesABadConfiguration) {
  Press p;
  PressConfig c = Config();
  c.speed = 0.0;
  EXPECT_EQ(p.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.filter_time_constant_s = -0.01;
  EXPECT_EQ(p.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.max_travel = std::nan("");
  EXPECT_EQ(p.Configure(c), Status::kNotFinite);
  EXPECT_EQ(p.Configure(Config()), Status::kOk);
}

TEST(Press, ReachesTheSetpointAndMeasuresTheStiffness) {
  Press p;
  ASSERT_EQ(p.Configure(Config()), Status::kOk);
  const Wall wall;
  Vec3 tip(0.0101, 0.0, 0.05);
  p.Begin(Vec3(2.0, 0.0, 0.0), tip, tip, 0.003, true);
  EXPECT_NEAR((p.Velocity() - Vec3(0.003, 0.0, 0.0)).norm(), 0.0, 1e-15);  // normalised
  EXPECT_TRUE(PressOn(p, wall, tip) == Press::Progress::kReached);
  EXPECT_NEAR(p.measured_stiffness(), 2000.0, 1.0);
  EXPECT_GE(p.fit_samples(), 8u);
}

TEST(Press, AnObliquePressMeasuresTheStiffnessAlongTheNormal) {
  // Pressing at 60 degrees to the normal: the force grows with the travel times cos 60, and
  // the fit takes that out.
  Press p;
  ASSERT_EQ(p.Configure(Config()), Status::kOk);
  const Wall wall;
  Vec3 tip(0.0101, 0.0, 0.05);
  const Vec3 oblique(std::cos(1.0471975511965976), std::sin(1.0471975511965976), 0.0);
  p.Begin(oblique, tip, tip, 0.006, true);
  EXPECT_TRUE(PressOn(p, wall, tip) == Press::Progress::kReached);
  EXPECT_NEAR(p.measured_stiffness(), 2000.0, 2.0);
}

TEST(Press, TooFewSamplesMeasureNothing) {
  // A wall so stiff that the setpoint comes within a few cycles: no stiffness, not a guess.
  Press p;
  ASSERT_EQ(p.Configure(Config()), Status::kOk);
  Wall wall;
  wall.k = 1e6;
  Vec3 tip(0.0100001, 0.0, 0.05);
  p.Begin(Vec3::UnitX(), tip, tip, 0.003, true);
  EXPECT_TRUE(PressOn(p, wall, tip) == Press::Progress::kReached);
  EXPECT_EQ(p.measured_stiffness(), 0.0);
}

TEST(Press, AStiffPressTooShortToFitReportsItsRise) {
  // At a guarded move's speed on 8,000 N/m the force crosses the fit's band in 3-4 cycles
  // (the rig's stiff objects: 4-6): no fitted stiffness, but the rise's slope, for the
  // recorded points' deformation only.
  Press p;
  PressConfig c = Config();
  c.speed = 0.015;
  ASSERT_EQ(p.Configure(c), Status::kOk);
  Wall wall;
  wall.k = 8000.0;
  Vec3 tip(0.0100001, 0.0, 0.05);
  p.Begin(Vec3::UnitX(), tip, tip, 0.003, true);
  EXPECT_TRUE(PressOn(p, wall, tip) == Press::Progress::kReached);
  EXPECT_LT(p.fit_samples(), 8u);
  EXPECT_GE(p.fit_samples(), Press::kRiseLeastSamples);
  EXPECT_EQ(p.measured_stiffness(), 0.0);
  EXPECT_NEAR(p.rise_stiffness(), 8000.0, 1.0);
  // A press that fits reports no rise.
  Press slow;
  ASSERT_EQ(slow.Configure(Config()), Status::kOk);
  Vec3 at(0.0100001, 0.0, 0.05);
  slow.Begin(Vec3::UnitX(), at, at, 0.003, true);
  EXPECT_TRUE(PressOn(slow, wall, at) == Press::Progress::kReached);
  EXPECT_NEAR(slow.measured_stiffness(), 8000.0, 1.0);
  EXPECT_EQ(slow.rise_stiffness(), 0.0);
}

TEST(Press, LosesTheContactAfterThreeCyclesWithout) {
  Press p;
  ASSERT_EQ(p.Configure(Config()), Status::kOk);
  const Wall wall;
  const Vec3 free(0.0, 0.0, 0.05);  // short of the wall
  p.Begin(Vec3::UnitX(), free, free, 0.003, true);
  for (int i = 1; i < Press::kLostCycles; ++i)
    EXPECT_TRUE(p.Update(wall.Sense(free)) == Press::Progress::kPressing);
  EXPECT_TRUE(p.Update(wall.Sense(free)) == Press::Progress::kLost);
}

TEST(Press, IsHeldWhenTheSetpointStaysOutOfReach) {
  // The tip does not move (the force guard holds it) and the force stays under the setpoint.
  Press p;
  ASSERT_EQ(p.Configure(Config()), Status::kOk);
  const Wall wall;
  const Vec3 tip(0.0102, 0.0, 0.05);  // 0.4 N
  p.Begin(Vec3::UnitX(), tip, tip, 0.1, true);
  const int held_after = static_cast<int>(Press::kHeldTravelTimes * 0.006 / 0.003 / kDt);
  int cycles = 0;
  Press::Progress progress = Press::Progress::kPressing;
  while (progress == Press::Progress::kPressing && cycles < 10 * held_after) {
    progress = p.Update(wall.Sense(tip));
    ++cycles;
  }
  EXPECT_TRUE(progress == Press::Progress::kHeld);
  EXPECT_NEAR(cycles, held_after, 2);
}

TEST(Press, AFaceThatLooksUpEndsASidePressButNotATopPress) {
  Press p;
  ASSERT_EQ(p.Configure(Config()), Status::kOk);
  Wall wall;
  wall.normal = Vec3(0.1, 0.0, -0.995).normalized();  // the tip touches with its underside
  Vec3 tip(0.0101, 0.0, 0.05);
  p.Begin(Vec3::UnitX(), tip, tip, 0.003, true);
  int cycles = 0;
  Press::Progress progress = Press::Progress::kPressing;
  while (progress == Press::Progress::kPressing && cycles < 100) {
    progress = p.Update(wall.Sense(tip));
    ++cycles;
  }
  EXPECT_TRUE(progress == Press::Progress::kTopFace);
  EXPECT_EQ(cycles, Press::kTopFaceCycles);
  // A top probe presses on such a face.
  tip = Vec3(0.0101, 0.0, 0.05);
  p.Begin(Vec3::UnitX(), tip, tip, 0.003, false);
  EXPECT_TRUE(PressOn(p, wall, tip) == Press::Progress::kReached);
  EXPECT_EQ(p.top_face_cycles(), 0);
}

TEST(Press, OvershootsPastAnySurfaceTheGuardedMoveCouldHaveFound) {
  // A wall too soft to reach the setpoint within the travel.
  Press p;
  ASSERT_EQ(p.Configure(Config()), Status::kOk);
  Wall wall;
  wall.k = 50.0;
  Vec3 tip(0.0101, 0.0, 0.05);
  const Vec3 move_start(0.0, 0.0, 0.05);
  p.Begin(Vec3::UnitX(), tip, move_start, 0.014, true);
  EXPECT_TRUE(PressOn(p, wall, tip) == Press::Progress::kOvershot);
  EXPECT_NEAR(tip.x(), 0.014, 0.0002);
}

TEST(StiffnessPool, PoolsARunningMeanAndRestartsOnANewReading) {
  StiffnessPool pool;
  pool.Reset(2000.0);
  EXPECT_EQ(pool.value(), 2000.0);
  EXPECT_EQ(pool.presses(), 0);
  pool.Add(3000.0);  // the first press replaces the prior
  EXPECT_EQ(pool.value(), 3000.0);
  pool.Add(1000.0);
  EXPECT_NEAR(pool.value(), 2000.0, 1e-9);
  EXPECT_EQ(pool.stiffest(), 3000.0);
  pool.Restart();  // the old value stands until the next press
  EXPECT_NEAR(pool.value(), 2000.0, 1e-9);
  pool.Add(5000.0);
  EXPECT_EQ(pool.value(), 5000.0);
  EXPECT_EQ(pool.stiffest(), 5000.0);
  for (int i = 0; i < 100; ++i) pool.Add(4000.0);
  EXPECT_EQ(pool.presses(), StiffnessPool::kMaxPresses);
  EXPECT_NEAR(pool.value(), 4000.0, 1.0);
  // Past the cap each press moves the mean by its difference over kMaxPresses + 1: the
  // newer presses count, an old reading fades.
  const double before = pool.value();
  pool.Add(8000.0);
  EXPECT_NEAR(pool.value() - before, (8000.0 - before) / (StiffnessPool::kMaxPresses + 1), 1e-9);
}

}  // namespace
}  // namespace tactus::explore
