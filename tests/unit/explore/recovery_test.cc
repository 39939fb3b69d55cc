// The way out of an unwanted contact (firmware/core/explore/recovery.h): a back-off that runs
// into something again escapes along the path the tip came by, one still touching repeats
// for what it began for, one without a path backs off along the force, and every way out
// failing ends trapped; what it backed off from is kept across the chain and reset by a
// fresh one; near the object its moves are capped.
#include "firmware/core/explore/recovery.h"

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kDt = 0.0035;  // s, the explorer's cycle

// The default configuration: back-off 10 mm, escape 20 mm, 3 escapes, setpoint 1.5 N.
Recovery Configured() {
  Recovery r;
  EXPECT_EQ(r.Configure(ExplorerConfig{}), Status::kOk);
  r.Reset();
  return r;
}

// Near the object: inside the search circle round (0.45, 0), below the safe height.
const NearZone kZone{Eigen::Vector2d(0.45, 0.0), 0.090, 0.30};
const Vec3 kAt(0.45, 0.030, 0.05);

// The tip came 30 mm along +y to kAt, its path remembered every millimetre.
void WalkIn(Recovery& r) {
  for (int i = 0; i <= 30; ++i) r.Remember({Vec3(0.45, 0.001 * i, 0.05)});
}

TEST(Recovery, RefusesABadConfiguration) {
  Recovery r;
  ExplorerConfig c;
  c.max_escapes = 0;
  EXPECT_NE(r.Configure(c), Status::kOk);
  c = ExplorerConfig{};
  c.backoff_distance = -1.0;
  EXPECT_NE(r.Configure(c), Status::kOk);
  EXPECT_EQ(r.Configure(ExplorerConfig{}), Status::kOk);
}

TEST(Recovery, AWedgedBackOffEscapesAlongThePathItCame) {
  Recovery r = Configured();
  WalkIn(r);
  // A shaft contact while following: back off along the force (-x), capped near the object.
  ASSERT_EQ(r.BeginBackOff(State::kFollow, kAt, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(),
                           2.0, Event::kShaftContact, kZone),
            Recovery::Step::kBackingOff);
  EXPECT_TRUE(r.entered());
  EXPECT_EQ(r.event(), Event::kShaftContact);
  EXPECT_FALSE(r.escape_begun());
  EXPECT_TRUE(r.capped());
  EXPECT_NEAR((r.target() - (kAt + Vec3(-0.010, 0.0, 0.0))).norm(), 0.0, 1e-12);
  EXPECT_EQ(r.from(), PlaneSweep::BackedOffFrom::kPlane);
  // On the way: the same state, not entered again.
  EXPECT_EQ(
      r.UpdateBackOff({kAt}, false, false, Vec3::Zero(), kDt, Vec3::UnitX(), Vec3::UnitX(), kZone),
      Recovery::Step::kBackingOff);
  EXPECT_FALSE(r.entered());
  // Into something again (5 N, above twice the setpoint and above what it began with plus
  // the setpoint): an escape back along the path, -y, and the held contacts are to go.
  EXPECT_EQ(r.UpdateBackOff({kAt}, false, true, Vec3(0.0, 5.0, 0.0), kDt, Vec3::UnitX(),
                            Vec3::UnitX(), kZone),
            Recovery::Step::kEscaping);
  EXPECT_TRUE(r.entered());
  EXPECT_EQ(r.event(), Event::kWedged);
  EXPECT_TRUE(r.escape_begun());
  EXPECT_TRUE(r.capped());
  EXPECT_LT(r.target().y(), kAt.y() - 0.005);
  EXPECT_NEAR(r.target().x(), kAt.x(), 1e-12);
  EXPECT_EQ(r.escapes(), 1u);
  // Retraced far enough with the tip free: out.
  Recovery::Step step = Recovery::Step::kEscaping;
  Vec3 at = kAt;
  for (int i = 0; i < 20 && step == Recovery::Step::kEscaping; ++i) {
    at = r.target();
    step = r.UpdateEscape({at}, true, false, Vec3::Zero(), kDt, Vec3::UnitX(), kZone);
  }
  EXPECT_EQ(step, Recovery::Step::kEscaped);
  EXPECT_LE(at.y(), kAt.y() - 0.020 + 1e-9);
}

TEST(Recovery, StillTouchingRepeatsForWhatItBeganForAndKeepsWhatItBackedOffFrom) {
  Recovery r = Configured();
  ASSERT_EQ(r.BeginBackOff(State::kTransit, kAt, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(),
                           2.0, Event::kUndercut, kZone),
            Recovery::Step::kBackingOff);
  r.set_from(PlaneSweep::BackedOffFrom::kWay);
  // Arrived, at rest, still pressed at 1 N: again, along the force, for what the first began for.
  const Vec3 there = r.target();
  EXPECT_EQ(r.UpdateBackOff({there}, true, true, Vec3(-1.0, 0.0, 0.0), kDt, Vec3::UnitY(),
                            Vec3::UnitX(), kZone),
            Recovery::Step::kBackingOff);
  EXPECT_TRUE(r.entered());
  EXPECT_EQ(r.event(), Event::kUndercut);
  EXPECT_EQ(r.backoff_cause(), Event::kUndercut);
  EXPECT_EQ(r.from(), PlaneSweep::BackedOffFrom::kWay);
  EXPECT_NEAR((r.target() - (there + Vec3(-0.010, 0.0, 0.0))).norm(), 0.0, 1e-12);
  // Arrived free: clear, on with what it backed off from.
  EXPECT_EQ(r.UpdateBackOff({r.target()}, true, false, Vec3::Zero(), kDt, Vec3::UnitY(),
                            Vec3::UnitX(), kZone),
            Recovery::Step::kClear);
  EXPECT_EQ(r.from(), PlaneSweep::BackedOffFrom::kWay);
  // A fresh back-off (from a press) starts clean.
  r.BeginBackOff(State::kPress, kAt, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 2.0,
                 Event::kShaftContact, kZone);
  EXPECT_EQ(r.from(), PlaneSweep::BackedOffFrom::kPlane);
}

TEST(Recovery, WithoutAPathItBacksOffAlongTheForceUntilTrapped) {
  Recovery r = Configured();
  // No path remembered: each escape is a back-off along the force (here too faint to trust,
  // so outward), and the fourth way out is none: trapped.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.BeginEscape(State::kTransit, {kAt}, Vec3(0.0, 0.0, -0.2), Vec3::UnitX(),
                            Event::kUnexpectedContact, kZone),
              Recovery::Step::kBackingOff);
    EXPECT_TRUE(r.escape_begun());
    EXPECT_NEAR((r.target() - (kAt + Vec3(0.010, 0.0, 0.0))).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(r.BeginEscape(State::kBackOff, {kAt}, Vec3(0.0, 0.0, -0.2), Vec3::UnitX(),
                          Event::kUnexpectedContact, kZone),
            Recovery::Step::kTrapped);
  EXPECT_EQ(r.escapes(), 0u);
  // A new plane planned: the failures start again.
  r.Succeeded();
  EXPECT_EQ(r.BeginEscape(State::kTransit, {kAt}, Vec3::Zero(), Vec3::UnitX(),
                          Event::kUnexpectedContact, kZone),
            Recovery::Step::kBackingOff);
}

TEST(Recovery, FarFromTheObjectABackOffRunsAtFullSpeed) {
  Recovery r = Configured();
  const Vec3 high(0.45, 0.0, 0.35);  // above the safe height
  r.BeginBackOff(State::kTransit, high, Vec3(0.0, 0.0, 2.0), Vec3::Zero(), Vec3::Zero(), 2.0,
                 Event::kUnexpectedContact, kZone);
  EXPECT_FALSE(r.capped());
  EXPECT_TRUE(kZone.Near(kAt));
  EXPECT_FALSE(kZone.Near(high));
  EXPECT_FALSE(kZone.Near(Vec3(0.45 + 0.095, 0.0, 0.05)));  // outside the search circle
}

}  // namespace
}  // namespace tactus::explore
