// The back-off (firmware/core/explore/back_off.h): away along a firm force, along the fallback
// when the force is faint, back the way it came when the force points on along the push,
// never below the floor; wedged when it runs into something, when it is held, or when it ends
// still touching after its repeats.
#include "firmware/core/explore/back_off.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kDt = 0.0035;  // s, the explorer's cycle

BackOffConfig Config() {
  BackOffConfig c;
  c.distance = 0.010;
  c.floor_z = 0.011;
  c.force_setpoint_n = 1.5;
  return c;
}

const Vec3 kFrom(0.40, 0.0, 0.05);

TEST(BackOff, RefusesABadConfiguration) {
  BackOff b;
  BackOffConfig c = Config();
  c.distance = 0.0;
  EXPECT_EQ(b.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.force_setpoint_n = -1.0;
  EXPECT_EQ(b.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.floor_z = std::nan("");
  EXPECT_EQ(b.Configure(c), Status::kNotFinite);
  EXPECT_EQ(b.Configure(Config()), Status::kOk);
}

TEST(BackOff, GoesAlongAFirmForceAndAlongTheFallbackWhenTheForceIsFaint) {
  BackOff b;
  ASSERT_EQ(b.Configure(Config()), Status::kOk);
  b.Begin(kFrom, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3(0.0, 1.0, 0.0), 2.0, false);
  EXPECT_NEAR((b.Target() - (kFrom + Vec3(-0.010, 0.0, 0.0))).norm(), 0.0, 1e-12);
  EXPECT_NEAR(b.force_at_begin(), 2.0, 1e-12);
  // 0.3 N: below BackOff::kTrustForceN its direction is noise.
  b.Begin(kFrom, Vec3(-0.3, 0.0, 0.0), Vec3::Zero(), Vec3(0.0, 2.0, 0.0), 0.3, false);
  EXPECT_NEAR((b.Target() - (kFrom + Vec3(0.0, 0.010, 0.0))).norm(), 0.0, 1e-12);
  // No fallback either: up.
  b.Begin(kFrom, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.0, false);
  EXPECT_NEAR((b.Target() - (kFrom + Vec3(0.0, 0.0, 0.010))).norm(), 0.0, 1e-12);
}

TEST(BackOff, AForceAlongThePushGoesBackTheWayTheTipCame) {
  // A press along +x reads a "force" along +x too: a wrong reading (a bias jump), not the
  // surface pushing back. Backing off along it would press on.
  BackOff b;
  ASSERT_EQ(b.Configure(Config()), Status::kOk);
  b.Begin(kFrom, Vec3(1.0, 0.2, 0.0), Vec3(1.0, 0.0, 0.0), Vec3::Zero(), 1.0, false);
  EXPECT_NEAR((b.Target() - (kFrom + Vec3(-0.010, 0.0, 0.0))).norm(), 0.0, 1e-12);
}

TEST(BackOff, NeverGoesBelowTheFloor) {
  BackOff b;
  ASSERT_EQ(b.Configure(Config()), Status::kOk);
  const Vec3 low(0.40, 0.0, 0.012);
  // A shaft contact low on the object pushes down and out: the move keeps its heading out
  // and its length, and ends on the floor.
  b.Begin(low, Vec3(-1.0, 0.0, -1.0), Vec3::Zero(), Vec3::Zero(), 1.4, false);
  EXPECT_NEAR(b.Target().z(), 0.011, 1e-12);
  EXPECT_NEAR((b.Target() - low).norm(), 0.010, 1e-12);
  EXPECT_LT(b.Target().x(), low.x() - 0.009);
  // Straight down: up instead.
  b.Begin(low, Vec3(0.0, 0.0, -1.0), Vec3::Zero(), Vec3::Zero(), 1.0, false);
  EXPECT_NEAR((b.Target() - (low + Vec3(0.0, 0.0, 0.010))).norm(), 0.0, 1e-12);
}

TEST(BackOff, EndsClearMovingOrWedgedIntoSomething) {
  BackOff b;
  ASSERT_EQ(b.Configure(Config()), Status::kOk);
  b.Begin(kFrom, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 2.0, false);
  EXPECT_EQ(b.Update(kFrom, false, true, 1.0, kDt), BackOff::Progress::kMoving);
  // Not there yet, or there and still moving.
  EXPECT_EQ(b.Update(b.Target(), false, false, 0.0, kDt), BackOff::Progress::kMoving);
  EXPECT_EQ(b.Update(b.Target(), true, false, 0.0, kDt), BackOff::Progress::kClear);
  // A faint reading at the end is not a touch.
  EXPECT_EQ(b.Update(b.Target(), true, true, 0.4, kDt), BackOff::Progress::kClear);
  // Into something on the way: past the force it began with plus the setpoint (2 + 1.5 N).
  b.Begin(kFrom, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 2.0, false);
  EXPECT_EQ(b.Update(kFrom, false, true, 3.4, kDt), BackOff::Progress::kMoving);
  EXPECT_EQ(b.Update(kFrom, false, true, 3.6, kDt), BackOff::Progress::kWedged);
  // From a faint force the bound is twice the setpoint.
  b.Begin(kFrom, Vec3(-0.2, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 0.2, false);
  EXPECT_EQ(b.Update(kFrom, false, true, 2.9, kDt), BackOff::Progress::kMoving);
  EXPECT_EQ(b.Update(kFrom, false, true, 3.1, kDt), BackOff::Progress::kWedged);
  // Out of contact, no force counts.
  b.Begin(kFrom, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 2.0, false);
  EXPECT_EQ(b.Update(kFrom, false, false, 9.0, kDt), BackOff::Progress::kMoving);
}

TEST(BackOff, WhatItRunsIntoIsMeasuredFromTheForceNowWhateverItsDirection) {
  // An undercut or a jumped reading backs off along a fallback, not along the force: the
  // force it leaves still counts. From 2.8 N, 3.1 N is not a new contact (it was 3 N
  // measured from zero: a rounded box's lower edge escaped at once, and was trapped).
  BackOff b;
  ASSERT_EQ(b.Configure(Config()), Status::kOk);
  b.Begin(kFrom, Vec3::Zero(), Vec3::Zero(), Vec3(-1.0, 0.0, 0.0), 2.8, false);
  EXPECT_NEAR((b.Target() - (kFrom + Vec3(-0.010, 0.0, 0.0))).norm(), 0.0, 1e-12);
  EXPECT_EQ(b.Update(kFrom, false, true, 3.1, kDt), BackOff::Progress::kMoving);
  EXPECT_EQ(b.Update(kFrom, false, true, 4.2, kDt), BackOff::Progress::kMoving);
  EXPECT_EQ(b.Update(kFrom, false, true, 4.4, kDt), BackOff::Progress::kWedged);
}

TEST(BackOff, HeldByTheGuardItIsWedgedAfterItsTimeout) {
  BackOff b;
  ASSERT_EQ(b.Configure(Config()), Status::kOk);
  b.Begin(kFrom, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 2.0, false);
  int cycles = 0;
  while (b.Update(kFrom, true, true, 2.0, kDt) == BackOff::Progress::kMoving && cycles < 10000)
    ++cycles;
  EXPECT_NEAR((cycles + 1) * kDt, BackOff::kTimeoutS, kDt);
  // Begun again, the clock starts again.
  b.Begin(kFrom, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 2.0, false);
  EXPECT_EQ(b.Update(kFrom, true, true, 2.0, kDt), BackOff::Progress::kMoving);
}

TEST(BackOff, EndingStillTouchingRepeatsThenIsWedged) {
  BackOff b;
  ASSERT_EQ(b.Configure(Config()), Status::kOk);
  b.Begin(kFrom, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 2.0, false);
  for (int i = 0; i < BackOff::kMaxRepeats; ++i) {
    ASSERT_EQ(b.Update(b.Target(), true, true, 1.0, kDt), BackOff::Progress::kStillTouching);
    b.Begin(b.Target(), Vec3(-1.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 1.0, true);
  }
  EXPECT_EQ(b.Update(b.Target(), true, true, 1.0, kDt), BackOff::Progress::kWedged);
  // A fresh back-off counts its repeats from zero.
  b.Begin(kFrom, Vec3(-2.0, 0.0, 0.0), Vec3::Zero(), Vec3::Zero(), 2.0, false);
  EXPECT_EQ(b.Update(b.Target(), true, true, 1.0, kDt), BackOff::Progress::kStillTouching);
}

}  // namespace
}  // namespace tactus::explore
