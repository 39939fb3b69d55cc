// The escape along the free path (firmware/core/explore/escape.h): it heads back the way the
// tip came, merges straight stretches into one leg but not a corner, counts as out only after
// retracing its distance with the tip free, and stops trapped after its failed escapes; a tool
// that turned on the way (a leaned follow's lean turning with the tip) is turned back as it was
// at each point it retraces.
#include "firmware/core/explore/escape.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kDt = 0.0035;  // s, the explorer's cycle

EscapeConfig Config() {
  EscapeConfig c;
  c.distance = 0.010;
  c.max_escapes = 3;
  c.path_spacing = 0.0015;
  c.force_setpoint_n = 1.5;
  return c;
}

// The tip came 20 mm along +x, then turned and went 10 mm along +y (to (20, 10) mm), its
// path remembered every 2 mm (and the cycles between, closer than the spacing, not).
void WalkAnL(Escape& e) {
  for (int i = 0; i <= 20; ++i) e.Remember({Vec3(0.001 * (i - i % 2), 0.0, 0.05)});
  for (int i = 1; i <= 10; ++i) e.Remember({Vec3(0.020, 0.001 * (i - i % 2), 0.05)});
}

TEST(Escape, RefusesABadConfiguration) {
  Escape e;
  EscapeConfig c = Config();
  c.max_escapes = 0;
  EXPECT_EQ(e.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.distance = -1.0;
  EXPECT_EQ(e.Configure(c), Status::kInvalidArgument);
  c = Config();
  c.path_spacing = std::nan("");
  EXPECT_EQ(e.Configure(c), Status::kNotFinite);
  EXPECT_EQ(e.Configure(Config()), Status::kOk);
}

TEST(Escape, WithoutAPathTheExplorerBacksOffUntilTrapped) {
  Escape e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  e.Reset();
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(e.Begin({Vec3::Zero()}, 2.0, false), Escape::Start::kNoPath);
  EXPECT_EQ(e.Begin({Vec3::Zero()}, 2.0, false), Escape::Start::kTrapped);
  EXPECT_EQ(e.total(), 0u);  // none of them went along a path
}

TEST(Escape, HeadsBackToTheCornerThenAlongTheFirstLeg) {
  Escape e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  e.Reset();
  WalkAnL(e);
  Vec3 at(0.020, 0.010, 0.05);
  ASSERT_EQ(e.Begin({at}, 3.0, false), Escape::Start::kEscaping);
  EXPECT_EQ(e.total(), 1u);
  // The straight 10 mm along y is one leg: to the corner, not to the next point.
  EXPECT_LT((e.Target() - Vec3(0.020, 0.0, 0.05)).norm(), 1e-12);
  // Moving: not there yet.
  EXPECT_EQ(e.Update({at}, false, false, 0.0, kDt), Escape::Progress::kMoving);
  // At the corner and at rest, 10 mm retraced but still touching: on along the x leg.
  at = e.Target();
  EXPECT_EQ(e.Update({at}, true, true, 0.2, kDt), Escape::Progress::kMoving);
  EXPECT_LT(e.Target().y(), 1e-12);
  EXPECT_LT(e.Target().x(), 0.020 - 1e-3);
  // There, free, and far enough back: out.
  at = e.Target();
  EXPECT_EQ(e.Update({at}, true, false, 0.0, kDt), Escape::Progress::kOut);
}

TEST(Escape, RunningIntoSomethingOrHeldBackFailsAndTheThirdFailureTraps) {
  Escape e;
  ASSERT_EQ(e.Configure(Config()), Status::kOk);
  e.Reset();
  WalkAnL(e);
  const Vec3 at(0.020, 0.010, 0.05);
  ASSERT_EQ(e.Begin({at}, 1.0, false), Escape::Start::kEscaping);
  // A force up to twice the setpoint (above what it began with plus the setpoint) is not a
  // new contact; above it is.
  EXPECT_EQ(e.Update({at}, false, true, 2.9, kDt), Escape::Progress::kMoving);
  EXPECT_EQ(e.Update({at}, false, true, 3.1, kDt), Escape::Progress::kBlocked);
  EXPECT_EQ(e.Begin({at}, 3.1, true), Escape::Start::kEscaping);
  // Held back (no contact, never arriving) past the leg's timeout.
  Escape::Progress p = Escape::Progress::kMoving;
  int cycles = 0;
  while (p == Escape::Progress::kMoving && cycles < 10000) {
    p = e.Update({at}, false, false, 0.0, kDt);
    ++cycles;
  }
  EXPECT_EQ(p, Escape::Progress::kBlocked);
  EXPECT_NEAR(cycles * kDt, Escape::kLegTimeoutS, 2 * kDt);
  EXPECT_EQ(e.Begin({at}, 0.0, true), Escape::Start::kEscaping);  // the second failure
  EXPECT_EQ(e.Update({at}, false, true, 3.1, kDt), Escape::Progress::kBlocked);
  EXPECT_EQ(e.Begin({at}, 3.1, true), Escape::Start::kTrapped);  // the third
  // Retries are one escape; a success clears the failures.
  EXPECT_EQ(e.total(), 1u);
  e.Succeeded();
  EXPECT_EQ(e.Begin({at}, 0.0, true), Escape::Start::kEscaping);
}

}  // namespace

TEST(Escape, TurnsTheToolBackAsItWasAtEachPointItRetraces) {
  Escape e;
  EscapeConfig c = Config();
  c.distance = 0.050;  // retraced to the path's start
  ASSERT_EQ(e.Configure(c), Status::kOk);
  e.Reset();
  // A straight 20 mm along +x, the lean (45 degrees about y, then about an axis turning
  // round z) turning 0.05 rad every 2 mm; and a turn in place at the start, 0.3 rad.
  auto tilt_at = [](double a) -> Vec3 { return 0.785 * Vec3(std::sin(a), std::cos(a), 0.0); };
  for (int k = 0; k <= 6; ++k) e.Remember({Vec3(0.0, 0.0, 0.05), tilt_at(0.05 * k)});
  for (int i = 1; i <= 10; ++i) e.Remember({Vec3(0.002 * i, 0.0, 0.05), tilt_at(0.3 + 0.05 * i)});
  const Waypoint at{Vec3(0.020, 0.0, 0.05), tilt_at(0.8), 0.8};
  ASSERT_EQ(e.Begin(at, 3.0, false), Escape::Start::kEscaping);
  // The straight line merges points only while the tilt stays within kTiltStraightness of the
  // start's (0.1 rad of this turn is 0.0785 rad of tilt: two points of 0.05 rad, not three).
  const Waypoint first = e.TargetPose();
  EXPECT_GT((first.tilt - at.tilt).norm(), 0.0);
  EXPECT_LE((first.tilt - at.tilt).norm(), Escape::kTiltStraightness);
  EXPECT_LT(first.position.x(), 0.0195);
  // At the point's position but not yet turned to its tilt: not there yet.
  EXPECT_EQ(e.Update({first.position, at.tilt}, true, false, 0.0, kDt), Escape::Progress::kMoving);
  EXPECT_TRUE(e.TargetPose().position == first.position);
  // Turned too: on to the next point.
  EXPECT_EQ(e.Update(first, true, false, 0.0, kDt), Escape::Progress::kMoving);
  EXPECT_FALSE(e.TargetPose().position == first.position);
  // Back to the start, where the turn in place is retraced as points of its own.
  Waypoint now = e.TargetPose();
  int turns_in_place = 0;
  for (int i = 0; i < 40; ++i) {
    const Escape::Progress p = e.Update(now, true, false, 0.0, kDt);
    if (p == Escape::Progress::kOut) break;
    ASSERT_EQ(p, Escape::Progress::kMoving);
    if (e.TargetPose().position == now.position && !(e.TargetPose().tilt == now.tilt))
      ++turns_in_place;
    now = e.TargetPose();
  }
  EXPECT_GE(turns_in_place, 3);
  EXPECT_NEAR((now.tilt - tilt_at(0.0)).norm(), 0.0, 1e-12);
}

}  // namespace tactus::explore
