// One-DoF jerk-limited profiles: analytic minimum times, final states, limits.
#include "firmware/core/motion/jerk_profile.h"

#include <limits>

#include "common/random.h"
#include "tests/support/motion_fixtures.h"
#include "tests/support/test.h"

namespace tactus::motion {
namespace {

using testing::AnalyticRestToRest;
using testing::RandomFeasibleState;
using testing::RandomLimits;

#if defined(TACTUS_MINITEST)
constexpr int kCases = 2000;
#else
constexpr int kCases = 20000;
#endif

void ExpectArrives(const Profile& p, double target, const Limits& l, bool started_inside) {
  const State end = p.End();
  // Relative to the path: a start far outside the limits can swing out a long way first.
  const double path = p.duration() * p.PeakVelocity();
  EXPECT_NEAR(end.position, target, 1e-8 * (1.0 + std::fabs(target)) + 1e-12 * path);
  EXPECT_NEAR(end.velocity, 0.0, 1e-8);
  EXPECT_NEAR(end.acceleration, 0.0, 1e-8);
  if (started_inside) {
    EXPECT_LE(p.PeakVelocity(), l.velocity * (1.0 + 1e-9));
    EXPECT_LE(p.PeakAcceleration(), l.acceleration * (1.0 + 1e-9));
  }
}

TEST(JerkProfile, RestToRestMatchesTheAnalyticMinimumTime) {
  Random random(31);
  double worst = 0.0;
  for (int i = 0; i < kCases; ++i) {
    const Limits l = RandomLimits(random);
    const double d = std::exp(random.Uniform(std::log(1e-5), std::log(2.0)));
    const double sign = random.Uniform() < 0.5 ? -1.0 : 1.0;
    const Result<Profile> p = Profile::ToPosition({0.3, 0.0, 0.0}, 0.3 + sign * d, l);
    ASSERT_TRUE(p.ok());
    const double expected = AnalyticRestToRest(d, l);
    worst = std::fmax(worst, std::fabs(p.value().duration() - expected) / expected);
    ExpectArrives(p.value(), 0.3 + sign * d, l, true);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(JerkProfile, ArrivesFromAnyStateWithinTheLimits) {
  Random random(32);
  for (int i = 0; i < kCases; ++i) {
    const Limits l = RandomLimits(random);
    const State start = RandomFeasibleState(random, l);
    const double target = random.Uniform(-1.0, 1.0);
    const Result<Profile> p = Profile::ToPosition(start, target, l);
    ASSERT_TRUE(p.ok());
    ExpectArrives(p.value(), target, l, true);
  }
}

TEST(JerkProfile, BrakesIntoTheLimitsFromOutside) {
  Random random(33);
  for (int i = 0; i < kCases / 10; ++i) {
    const Limits l = RandomLimits(random);
    const State start{0.0, random.Uniform(-3.0, 3.0) * l.velocity,
                      random.Uniform(-3.0, 3.0) * l.acceleration};
    const double target = random.Uniform(-1.0, 1.0);
    const Result<Profile> p = Profile::ToPosition(start, target, l);
    ASSERT_TRUE(p.ok());
    ExpectArrives(p.value(), target, l, false);
    // Once back inside, it stays inside: the end of the first ramp is within a_max.
    EXPECT_LE(std::fabs(p.value().At(p.value().segment(0).duration).acceleration),
              std::fmax(l.acceleration, std::fabs(start.acceleration)) * (1.0 + 1e-9));
  }
}

TEST(JerkProfile, TakesAPrescribedLongerDuration) {
  Random random(34);
  int solved = 0;
  for (int i = 0; i < kCases / 4; ++i) {
    const Limits l = RandomLimits(random);
    const State start = RandomFeasibleState(random, l);
    const double target = random.Uniform(-1.0, 1.0);
    const double fastest = Profile::ToPosition(start, target, l).value().duration();
    const double wanted = fastest * random.Uniform(1.0, 3.0);
    const Result<Profile> p = Profile::ToPositionIn(start, target, l, wanted);
    if (!p.ok()) continue;  // a blocked duration (the start already overshoots): counted below
    ++solved;
    EXPECT_NEAR(p.value().duration(), wanted, 1e-9 * wanted);
    ExpectArrives(p.value(), target, l, true);
  }
  EXPECT_GE(solved, kCases / 4 * 95 / 100);
}

TEST(JerkProfile, ReachesATargetVelocity) {
  Random random(35);
  for (int i = 0; i < kCases / 4; ++i) {
    const Limits l = RandomLimits(random);
    const State start{0.0, random.Uniform(-1.0, 1.0) * l.velocity,
                      random.Uniform(-1.0, 1.0) * l.acceleration};
    const double v1 = random.Uniform(-1.2, 1.2) * l.velocity;  // clamped to the limit
    const Result<Profile> p = Profile::ToVelocity(start, v1, l);
    ASSERT_TRUE(p.ok());
    const State end = p.value().End();
    EXPECT_NEAR(end.velocity, std::fmax(-l.velocity, std::fmin(l.velocity, v1)), 1e-9);
    EXPECT_NEAR(end.acceleration, 0.0, 1e-9);
  }
}

// The case of issue 27, found against Ruckig: braking (v0 < 0, a0 > 0: the velocity is
// coming up to zero) towards a target 41 um behind, between braking harder at once (short)
// and letting the acceleration come to zero first (beyond). The minimum is one braking
// pulse of 14.31 ms that never passes through zero acceleration; the family of a velocity
// peak at a = 0 takes 18.24 ms with two pulses.
TEST(JerkProfile, ABrakingStartReachesATargetBetweenItsStopsInOnePulse) {
  const Limits l{0.08, 0.8, 100.0};
  const State start{0.0817649, -0.0065840, 0.52567};
  const double target = 0.0817242;
  const Result<Profile> p = Profile::ToPosition(start, target, l);
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p.value().one_pulse());
  EXPECT_NEAR(p.value().duration(), 0.0143122, 1e-6);
  ExpectArrives(p.value(), target, l, true);
  // The acceleration keeps its sign (positive here) until the end; the velocity rises
  // monotonically to zero.
  double last_v = start.velocity;
  for (int k = 1; k < 200; ++k) {
    const State s = p.value().At(p.value().duration() * k / 200.0);
    EXPECT_GT(s.acceleration, 0.0);
    EXPECT_GE(s.velocity, last_v - 1e-15);
    EXPECT_LE(s.velocity, 1e-15);
    last_v = s.velocity;
  }
  // The two-pulse family's fastest (where a longer stretch begins) is the 18.24 ms.
  Profile scratch;
  EXPECT_NEAR(Profile::StretchFrom(start, target, l, p.value(), scratch), 0.01824, 1e-4);
  EXPECT_FALSE(scratch.one_pulse());
}

// Braking starts with a target between their two stops, drawn over random limits: the
// one-pulse brake arrives within the limits, is never slower than the two-pulse family,
// and durations from the two-pulse family's fastest on can be taken (those between are
// blocked, and refused, never given wrong).
TEST(JerkProfile, EveryBrakingStartBetweenItsStopsTakesOnePulse) {
  Random random(36);
  int eligible = 0, one_pulse = 0, faster = 0;
  for (int i = 0; i < kCases / 4; ++i) {
    const Limits l = RandomLimits(random);
    State start;
    double target = 0.0;
    if (!testing::RandomBrakingCase(random, l, start, target)) continue;
    ++eligible;
    const Result<Profile> p = Profile::ToPosition(start, target, l);
    ASSERT_TRUE(p.ok());
    ExpectArrives(p.value(), target, l, true);
    if (!p.value().one_pulse()) continue;
    ++one_pulse;
    Profile scratch;
    const double from = Profile::StretchFrom(start, target, l, p.value(), scratch);
    EXPECT_GE(from, p.value().duration() * (1.0 - 1e-12));
    if (from > p.value().duration() * (1.0 + 1e-6)) ++faster;
    const double inside = 0.5 * (p.value().duration() + from);
    if (from > p.value().duration() * (1.0 + 1e-6)) {
      EXPECT_FALSE(Profile::ToPositionIn(start, target, l, inside).ok());
    }
    const double longer = from * 1.5;
    const Result<Profile> stretched = Profile::ToPositionIn(start, target, l, longer);
    if (stretched.ok()) {
      EXPECT_NEAR(stretched.value().duration(), longer, 1e-9 * longer);
      ExpectArrives(stretched.value(), target, l, true);
    }
  }
  EXPECT_GE(eligible, kCases / 8);
  EXPECT_EQ(one_pulse, eligible);
  EXPECT_GE(faster, one_pulse / 2);
}

TEST(JerkProfile, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Limits good;
  EXPECT_EQ(Profile::ToPosition({nan, 0, 0}, 1.0, good).status(), Status::kInvalidArgument);
  EXPECT_EQ(Profile::ToPosition({0, 0, 0}, nan, good).status(), Status::kInvalidArgument);
  EXPECT_EQ(Profile::ToPosition({0, 0, 0}, 1.0, Limits{0.0, 1.0, 1.0}).status(),
            Status::kInvalidArgument);
  EXPECT_EQ(Profile::ToVelocity({0, 0, 0}, 1.0, Limits{1.0, -1.0, 1.0}).status(),
            Status::kInvalidArgument);
  const Result<Profile> bad = Profile::ToPosition({nan, 0, 0}, 1.0, good);
  EXPECT_TRUE(std::isfinite(bad.value().duration()));
}

}  // namespace
}  // namespace tactus::motion
