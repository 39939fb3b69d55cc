// The core's teleoperation skill: fresh targets move the tip, a stale stream holds it, the
// workspace clamps the target, bad input is refused; and through the Controller the operator's
// mission re-zeroes first and stops latched on a trip.
#include "firmware/core/teleop/teleop_skill.h"

#include <limits>

#include "tests/support/test.h"

namespace tactus::teleop {
namespace {

constexpr std::uint64_t kMs = 1'000'000;
const Vec3 kAt(0.4, 0.0, 0.2);  // where the motion is

TeleopSkill Configured(TeleopConfig c = {}) {
  TeleopSkill s;
  EXPECT_EQ(s.Configure(c, Vec3(0.2, -0.3, 0.0), Vec3(0.7, 0.3, 0.6)), Status::kOk);
  return s;
}

TEST(TeleopSkill, HoldsUntilTheFirstTargetThenMovesToIt) {
  TeleopSkill s = Configured();
  s.Start(Vec3(0.4, 0.0, 0.2), 0);
  EXPECT_TRUE(s.Update(10 * kMs, false, kAt).mode == explore::MotionMode::kHold);
  EXPECT_TRUE(s.stale());
  s.Offer(Vec3(0.41, 0.0, 0.2), 12 * kMs);
  // 10 mm away: the distance over the tracking time is 0.2 m/s, capped at the speed.
  explore::ExplorerOutputs o = s.Update(14 * kMs, false, kAt);
  EXPECT_TRUE(o.mode == explore::MotionMode::kVelocity);
  EXPECT_NEAR(o.target.x(), TeleopConfig{}.max_speed, 1e-12);
  EXPECT_NEAR(o.target.y(), 0.0, 1e-12);
  EXPECT_FALSE(s.stale());
  // 1 mm away: 20 mm/s, slowing as it arrives.
  o = s.Update(15 * kMs, false, Vec3(0.409, 0.0, 0.2));
  EXPECT_NEAR(o.target.x(), 0.001 / TeleopConfig{}.tracking_time_s, 1e-9);
}

TEST(TeleopSkill, AStaleStreamHoldsTheTipAndAFreshOneMovesItAgain) {
  TeleopSkill s = Configured();
  s.Start(Vec3(0.4, 0.0, 0.2), 0);
  s.Offer(Vec3(0.42, 0.0, 0.2), 1 * kMs);
  EXPECT_TRUE(s.Update(50 * kMs, false, kAt).mode == explore::MotionMode::kVelocity);  // 49 ms old
  EXPECT_TRUE(s.Update(52 * kMs, false, kAt).mode == explore::MotionMode::kHold);      // 51 ms
  EXPECT_TRUE(s.stale());
  EXPECT_EQ(s.stale_cycles(), 1u);
  s.Offer(Vec3(0.43, 0.0, 0.2), 60 * kMs);
  EXPECT_TRUE(s.Update(61 * kMs, false, kAt).mode == explore::MotionMode::kVelocity);
}

TEST(TeleopSkill, HoldsWhileTheSensorReZeroes) {
  TeleopSkill s = Configured();
  s.Start(Vec3(0.4, 0.0, 0.2), 0);
  s.Offer(Vec3(0.42, 0.0, 0.2), 1 * kMs);
  EXPECT_TRUE(s.Update(2 * kMs, true, kAt).mode == explore::MotionMode::kHold);
  EXPECT_TRUE(s.Update(3 * kMs, false, kAt).mode == explore::MotionMode::kVelocity);
}

TEST(TeleopSkill, TheTargetStaysInsideTheWorkspace) {
  TeleopSkill s = Configured();
  s.Start(Vec3(0.4, 0.0, 0.2), 0);
  s.Offer(Vec3(0.9, 0.0, -0.1), 1 * kMs);  // beyond x and under the table
  EXPECT_NEAR(s.target().x(), 0.7 - 0.002, 1e-12);
  EXPECT_NEAR(s.target().z(), 0.002, 1e-12);
  EXPECT_EQ(s.clamped(), 1u);
}

TEST(TeleopSkill, RefusesBadInput) {
  TeleopSkill s = Configured();
  s.Start(Vec3(0.4, 0.0, 0.2), 0);
  s.Offer(Vec3(0.42, 0.0, 0.2), 1 * kMs);
  s.Offer(Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.2), 2 * kMs);
  EXPECT_EQ(s.rejected(), 1u);
  EXPECT_NEAR(s.target().x(), 0.42, 1e-12);  // the last good one
  TeleopSkill bad;
  TeleopConfig c;
  c.stale_s = 0.0;
  EXPECT_EQ(bad.Configure(c, Vec3::Zero(), Vec3::Ones()), Status::kInvalidArgument);
  c = TeleopConfig{};
  c.max_speed = -1.0;
  EXPECT_EQ(bad.Configure(c, Vec3::Zero(), Vec3::Ones()), Status::kInvalidArgument);
  EXPECT_EQ(bad.Configure(TeleopConfig{}, Vec3::Ones(), Vec3::Zero()), Status::kInvalidArgument);
  c = TeleopConfig{};
  c.tracking_time_s = 0.0;
  EXPECT_EQ(bad.Configure(c, Vec3::Zero(), Vec3::Ones()), Status::kInvalidArgument);
  c = TeleopConfig{};
  c.workspace_margin = 0.6;  // leaves nothing of a 1 m box
  EXPECT_EQ(bad.Configure(c, Vec3::Zero(), Vec3::Ones()), Status::kInvalidArgument);
}

TEST(TeleopSkill, TurnsTheToolWithTheTargetAndHoldsItsTurnWhileTheTipHolds) {
  TeleopSkill s = Configured();
  const Vec3 now_tilt(0.0, 0.1, 0.0);  // where the tool is turned now
  s.Start(kAt, 0, now_tilt);
  // Before the first target: a hold, the tool kept as it is (not turned back upright).
  explore::ExplorerOutputs o = s.Update(1 * kMs, false, kAt, now_tilt);
  EXPECT_TRUE(o.mode == explore::MotionMode::kHold);
  EXPECT_NEAR((o.tilt - now_tilt).norm(), 0.0, 1e-15);
  const Vec3 lean(0.3, 0.0, 0.0);
  s.Offer(Vec3(0.41, 0.0, 0.2), 2 * kMs, lean);
  o = s.Update(3 * kMs, false, kAt, now_tilt);
  EXPECT_TRUE(o.mode == explore::MotionMode::kVelocity);
  EXPECT_NEAR((o.tilt - lean).norm(), 0.0, 1e-15);
  // Stale: the tip holds and so does the tool, where it is commanded.
  o = s.Update(60 * kMs, false, kAt, Vec3(0.2, 0.0, 0.0));
  EXPECT_TRUE(o.mode == explore::MotionMode::kHold);
  EXPECT_NEAR((o.tilt - Vec3(0.2, 0.0, 0.0)).norm(), 0.0, 1e-15);
  // Re-zeroing holds the turn too.
  s.Offer(Vec3(0.41, 0.0, 0.2), 61 * kMs, lean);
  o = s.Update(62 * kMs, true, kAt, Vec3(0.25, 0.0, 0.0));
  EXPECT_NEAR((o.tilt - Vec3(0.25, 0.0, 0.0)).norm(), 0.0, 1e-15);
  // A non-finite tilt is refused with its target; the last good pair stays.
  s.Offer(Vec3(0.43, 0.0, 0.2), 63 * kMs, Vec3(std::numeric_limits<double>::infinity(), 0, 0));
  EXPECT_EQ(s.rejected(), 1u);
  EXPECT_NEAR(s.target().x(), 0.41, 1e-12);
  EXPECT_NEAR((s.tilt() - lean).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace tactus::teleop
