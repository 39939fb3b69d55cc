// The N-DoF online generator, re-planned every cycle against a plant that follows it.
#include "firmware/core/motion/trajectory_generator.h"

#include <cmath>
#include <limits>

#include "common/random.h"
#include "tests/support/test.h"

namespace tactus::motion {
namespace {

using Gen3 = TrajectoryGenerator<3>;
using Vec = Gen3::Vec;
constexpr double kDt = 0.001;

std::array<Limits, 3> TipLimits() {
  return {Limits{0.10, 0.5, 5.0}, Limits{0.08, 0.4, 4.0}, Limits{0.05, 0.3, 3.0}};
}

struct FollowResult {
  double planned_s = 0.0;  // the first plan's time to the target
  Gen3::State before;      // 50 ms before the planned end
  Gen3::State at_end;      // at the planned end (rounded up to a cycle)
  double max_off_line = 0.0;
  double worst_limit_ratio = 0.0;  // max over axes of |v|/v_max, |a|/a_max, |j|/j_max
  int jerk_reversals[3] = {0, 0, 0};
  bool phase_all_the_way = true;
};

// Follows the generator's output cycle by cycle (an ideal plant: the state it commands),
// re-planning every cycle to the same target, until the first plan's end.
FollowResult Follow(Gen3& gen, Gen3::State state, const Vec& target) {
  FollowResult run;
  const Vec start = state.position;
  const Vec line = (target - start).normalized();
  double last_jerk_sign[3] = {0, 0, 0};
  run.planned_s = gen.ToPosition(state, target, kDt).remaining_s;
  const int end_cycle = static_cast<int>(std::ceil(run.planned_s / kDt - 1e-9));
  const int before_cycle = static_cast<int>((run.planned_s - 0.05) / kDt);
  for (int cycle = 1; cycle <= end_cycle; ++cycle) {
    const Gen3::Step step = gen.ToPosition(state, target, kDt);
    if (step.sync != Sync::kPhase) run.phase_all_the_way = false;
    for (int i = 0; i < 3; ++i) {
      const Limits& l = gen.limits()[static_cast<std::size_t>(i)];
      const double jerk = (step.next.acceleration(i) - state.acceleration(i)) / kDt;
      run.worst_limit_ratio =
          std::fmax(run.worst_limit_ratio,
                    std::fmax(std::fabs(step.next.velocity(i)) / l.velocity,
                              std::fmax(std::fabs(step.next.acceleration(i)) / l.acceleration,
                                        std::fabs(jerk) / l.jerk)));
      const double sign = std::fabs(jerk) > 1e-3 * l.jerk ? (jerk > 0 ? 1.0 : -1.0) : 0.0;
      if (sign != 0.0 && last_jerk_sign[i] != 0.0 && sign != last_jerk_sign[i]) {
        ++run.jerk_reversals[i];
      }
      if (sign != 0.0) last_jerk_sign[i] = sign;
    }
    const Vec offset = step.next.position - start;
    run.max_off_line = std::fmax(run.max_off_line, (offset - offset.dot(line) * line).norm());
    state = step.next;
    if (cycle == before_cycle) run.before = state;
  }
  run.at_end = state;
  return run;
}

void ExpectSynchronousArrival(const FollowResult& run, const Gen3::State& start,
                              const Vec& target) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(run.at_end.position(i), target(i), 1e-9);
    EXPECT_NEAR(run.at_end.velocity(i), 0.0, 1e-9);
    // Every axis that has somewhere to go is still on its way 50 ms before the end.
    if (std::fabs(target(i) - start.position(i)) > 1e-3) {
      EXPECT_GT(std::fabs(run.before.position(i) - target(i)) + std::fabs(run.before.velocity(i)),
                1e-7);
    }
  }
}

TEST(TrajectoryGenerator, StraightLineFromRest) {
  Gen3 gen;
  ASSERT_EQ(gen.SetLimits(TipLimits()), Status::kOk);
  Random random(41);
  for (int trial = 0; trial < 20; ++trial) {
    Gen3::State state;
    state.position =
        Vec(random.Uniform(-0.1, 0.1), random.Uniform(-0.1, 0.1), random.Uniform(0, 0.1));
    const Vec target(random.Uniform(-0.1, 0.1), random.Uniform(-0.1, 0.1), random.Uniform(0, 0.1));
    const FollowResult run = Follow(gen, state, target);
    EXPECT_TRUE(run.phase_all_the_way);
    EXPECT_LT(run.max_off_line, 1e-12);
    EXPECT_LE(run.worst_limit_ratio, 1.0 + 1e-6);
    ExpectSynchronousArrival(run, state, target);
    for (int i = 0; i < 3; ++i) EXPECT_LE(run.jerk_reversals[i], 4);  // no chatter
  }
}

TEST(TrajectoryGenerator, TimeSynchronisedFromAMovingState) {
  Gen3 gen;
  ASSERT_EQ(gen.SetLimits(TipLimits()), Status::kOk);
  Random random(42);
  for (int trial = 0; trial < 20; ++trial) {
    Gen3::State state;
    state.velocity =
        Vec(random.Uniform(-0.03, 0.03), random.Uniform(-0.03, 0.03), random.Uniform(-0.02, 0.02));
    const Vec target(random.Uniform(-0.1, 0.1), random.Uniform(-0.1, 0.1), random.Uniform(0, 0.1));
    const FollowResult run = Follow(gen, state, target);
    EXPECT_LE(run.worst_limit_ratio, 1.0 + 1e-6);
    ExpectSynchronousArrival(run, state, target);
    for (int i = 0; i < 3; ++i) EXPECT_LE(run.jerk_reversals[i], 6);  // no chatter
  }
}

// The explorer's transits near the object run under a speed cap (docs/explore.md): the
// line's speed stays at the cap, on a line or axis by axis, and arrival is unchanged.
TEST(TrajectoryGenerator, ASpeedCapHoldsAPositionPlanBelowIt) {
  Random random(43);
  for (int trial = 0; trial < 20; ++trial) {
    Gen3 gen;
    ASSERT_EQ(gen.SetLimits(TipLimits()), Status::kOk);
    gen.SetSpeedCap(0.02);
    EXPECT_EQ(gen.speed_cap(), 0.02);
    Gen3::State state;
    // Half the trials from rest (a line), half moving slowly across it (axis by axis).
    if (trial % 2 == 1) state.velocity = Vec(0.0, random.Uniform(-0.01, 0.01), 0.0);
    const bool fast = trial % 4 == 3;  // moving faster than the cap: it slows to it first
    if (fast) state.velocity = Vec(0.0, 0.035, 0.0);
    const Vec target(random.Uniform(0.03, 0.1), random.Uniform(-0.1, 0.1), random.Uniform(0, 0.1));
    double fastest = 0.0;
    const FollowResult run = [&] {
      FollowResult r;
      const int cycles = 20000;
      for (int cycle = 0; cycle < cycles; ++cycle) {
        const Gen3::Step step = gen.ToPosition(state, target, kDt);
        const double speed =
            trial % 2 == 0 ? step.next.velocity.norm() : step.next.velocity.cwiseAbs().maxCoeff();
        if (!fast || cycle > 200) fastest = std::fmax(fastest, speed);
        state = step.next;
      }
      r.at_end = state;
      return r;
    }();
    EXPECT_LE(fastest, 0.02 + 1e-9);
    EXPECT_GT(fastest, 0.019);  // the cap, not something slower
    EXPECT_NEAR((run.at_end.position - target).norm(), 0.0, 1e-9);
    EXPECT_NEAR(run.at_end.velocity.norm(), 0.0, 1e-9);
  }
  // Removed, the same plan goes faster than the cap.
  Gen3 gen;
  ASSERT_EQ(gen.SetLimits(TipLimits()), Status::kOk);
  gen.SetSpeedCap(0.02);
  gen.SetSpeedCap(0.0);
  EXPECT_EQ(gen.speed_cap(), 0.0);
  const Gen3::State rest;
  const FollowResult run = Follow(gen, rest, Vec(0.1, 0.0, 0.0));
  EXPECT_GT(run.worst_limit_ratio, 0.99);
}

TEST(TrajectoryGenerator, AFollowedPlanIsKeptAndEqualsAFreshPlan) {
  // Fed its own output with the same target, the generator samples the plan it made; a
  // second generator, planning afresh from the same states (one that never saw them), must
  // agree: the remainder of a time-optimal synchronised plan is a plan from there. Not
  // always the same one: mid-move the velocity can turn parallel to what is left, and a
  // fresh plan then takes the straight line instead (measured: up to 2e-7 m or m/s apart).
  Random random(43);
  for (int trial = 0; trial < 10; ++trial) {
    Gen3 kept, fresh;
    ASSERT_EQ(kept.SetLimits(TipLimits()), Status::kOk);
    ASSERT_EQ(fresh.SetLimits(TipLimits()), Status::kOk);
    Gen3::State state;
    state.velocity = Vec(random.Uniform(-0.03, 0.03), random.Uniform(-0.03, 0.03), 0.0);
    const Vec target(random.Uniform(-0.1, 0.1), random.Uniform(-0.1, 0.1), random.Uniform(0, 0.1));
    double worst = 0.0;
    int followed = 0;
    for (int k = 0; k < 3000; ++k) {
      const Gen3::Step a = kept.ToPosition(state, target, kDt);
      followed += kept.followed_kept_plan() ? 1 : 0;
      Gen3 once;  // no memory: a fresh plan from exactly this state
      ASSERT_EQ(once.SetLimits(TipLimits()), Status::kOk);
      const Gen3::Step b = once.ToPosition(state, target, kDt);
      worst = std::fmax(worst, (a.next.position - b.next.position).cwiseAbs().maxCoeff());
      worst = std::fmax(worst, (a.next.velocity - b.next.velocity).cwiseAbs().maxCoeff());
      state = a.next;
    }
    EXPECT_EQ(followed, 2999);  // every update after the first
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT((state.position - target).norm(), 1e-9);
  }
  // A state off the plan (a measured one), another target or a velocity command plans
  // afresh.
  Gen3 gen;
  ASSERT_EQ(gen.SetLimits(TipLimits()), Status::kOk);
  Gen3::State s;
  const Vec target(0.05, 0.02, 0.01);
  s = gen.ToPosition(s, target, kDt).next;
  s = gen.ToPosition(s, target, kDt).next;
  EXPECT_TRUE(gen.followed_kept_plan());
  s.position(0) = std::nextafter(s.position(0), 1.0);
  s = gen.ToPosition(s, target, kDt).next;
  EXPECT_FALSE(gen.followed_kept_plan());
  s = gen.ToPosition(s, target + Vec(0.001, 0.0, 0.0), kDt).next;
  EXPECT_FALSE(gen.followed_kept_plan());
  s = gen.ToVelocity(s, Vec::Zero(), kDt).next;
  s = gen.ToPosition(s, target, kDt).next;
  EXPECT_FALSE(gen.followed_kept_plan());
}

// Re-planned every cycle to take `duration` from the first call: arrives then, not sooner.
TEST(TrajectoryGenerator, AStretchedPlanArrivesAtTheGivenTime) {
  Gen3 gen;
  ASSERT_EQ(gen.SetLimits(TipLimits()), Status::kOk);
  Random random(44);
  for (int trial = 0; trial < 10; ++trial) {
    Gen3::State state;
    if (trial % 2 == 1) {  // a moving start: time synchronisation, not the line
      state.velocity = Vec(random.Uniform(-0.03, 0.03), random.Uniform(-0.03, 0.03), 0.01);
    }
    const Vec target(random.Uniform(-0.1, 0.1), random.Uniform(-0.1, 0.1), random.Uniform(0, 0.1));
    const double fastest = gen.ToPosition(state, target, kDt).remaining_s;
    const double duration = fastest * 1.7 + 0.2;
    const int cycles = static_cast<int>(std::ceil(duration / kDt - 1e-9));
    double worst_ratio = 0.0;
    for (int cycle = 0; cycle < cycles; ++cycle) {
      const double left = duration - cycle * kDt;
      const Gen3::Step step = gen.ToPositionIn(state, target, left, kDt);
      EXPECT_EQ(step.status, Status::kOk);
      // In its last ~90 ms, while the stretched line brakes, a fresh plan from its state can
      // come out microseconds longer than the stretched plan had left (a braking axis cannot
      // take every longer time: jerk_profile.h, StretchFrom); bounded here by two cycles.
      if (left > 0.1) {
        EXPECT_NEAR(step.remaining_s, left, 1e-6) << "trial " << trial << " cycle " << cycle;
      } else {
        EXPECT_LE(step.remaining_s, left + 2.0 * kDt) << "trial " << trial << " cycle " << cycle;
      }
      if (cycle == cycles - 60) {
        EXPECT_GT((step.next.position - target).norm(), 1e-7);  // not there 60 ms early
      }
      for (int i = 0; i < 3; ++i) {
        const Limits& l = gen.limits()[static_cast<std::size_t>(i)];
        worst_ratio = std::fmax(worst_ratio, std::fabs(step.next.velocity(i)) / l.velocity);
        worst_ratio = std::fmax(worst_ratio, std::fabs(step.next.acceleration(i)) / l.acceleration);
      }
      state = step.next;
    }
    EXPECT_LT((state.position - target).norm(), 1e-9);
    EXPECT_LT(state.velocity.norm(), 1e-9);
    EXPECT_LE(worst_ratio, 1.0 + 1e-6);
  }
}

// Issue 27's braking axis (one pulse, 14.31 ms; longer profiles only from 18.24 ms) beside an
// axis that needs 16 ms from rest: the common time cannot be 16 ms, so both take 18.24 ms
// and arrive together (not one axis on its own time).
TEST(TrajectoryGenerator, ACommonTimeThatABrakingAxisCannotTakeMovesPastIt) {
  Gen3 gen;
  std::array<Limits, 3> limits;
  limits.fill(Limits{0.08, 0.8, 100.0});
  ASSERT_EQ(gen.SetLimits(limits), Status::kOk);
  Gen3::State state;
  state.position = Vec(0.0817649, 0.0, 0.0);
  state.velocity = Vec(-0.0065840, 0.0, 0.0);
  state.acceleration = Vec(0.52567, 0.0, 0.0);
  const double quarter = 0.004;  // a 16 ms rest-to-rest move: 2 j (T / 4)^3
  const Vec target(0.0817242, 2.0 * 100.0 * quarter * quarter * quarter, 0.0);
  const Profile braking =
      Profile::ToPosition({state.position(0), state.velocity(0), state.acceleration(0)}, target(0),
                          limits[0])
          .value();
  ASSERT_TRUE(braking.one_pulse());
  Profile scratch;
  const double two_pulse =
      Profile::StretchFrom({state.position(0), state.velocity(0), state.acceleration(0)}, target(0),
                           limits[0], braking, scratch);
  const Gen3::Step first = gen.ToPosition(state, target, kDt);
  EXPECT_EQ(first.sync, Sync::kTime);
  EXPECT_NEAR(first.remaining_s, two_pulse, 1e-9);
  // Followed to the end (the kept plan): both axes arrive at that time, not before.
  const int cycles = static_cast<int>(std::ceil(first.remaining_s / kDt - 1e-9));
  state = first.next;
  for (int cycle = 1; cycle < cycles; ++cycle) {
    if (cycle == cycles - 2) {
      EXPECT_GT(std::fabs(state.position(1) - target(1)), 1e-12);
    }
    state = gen.ToPosition(state, target, kDt).next;
  }
  EXPECT_LT((state.position - target).norm(), 1e-9);
  EXPECT_LT(state.velocity.norm(), 1e-9);
}

// A duration at or below the minimum is the fastest plan: ToPosition's step.
TEST(TrajectoryGenerator, AStretchShorterThanTheMinimumIsTheFastestPlan) {
  Gen3 a, b;
  ASSERT_EQ(a.SetLimits(TipLimits()), Status::kOk);
  ASSERT_EQ(b.SetLimits(TipLimits()), Status::kOk);
  Gen3::State state;
  state.velocity = Vec(0.02, -0.01, 0.0);
  const Vec target(0.05, 0.02, -0.03);
  const Gen3::Step fastest = a.ToPosition(state, target, kDt);
  const Gen3::Step stretched = b.ToPositionIn(state, target, 0.0, kDt);
  EXPECT_NEAR((fastest.next.position - stretched.next.position).norm(), 0.0, 1e-15);
  EXPECT_NEAR(fastest.remaining_s, stretched.remaining_s, 1e-12);
  // Non-finite: a brake, never NaN.
  const Gen3::Step bad =
      b.ToPositionIn(state, target, std::numeric_limits<double>::quiet_NaN(), kDt);
  EXPECT_EQ(bad.status, Status::kNotFinite);
  EXPECT_TRUE(bad.next.AllFinite());
}

TEST(TrajectoryGenerator, VelocityModeKeepsTheDirection) {
  Gen3 gen;
  ASSERT_EQ(gen.SetLimits(TipLimits()), Status::kOk);
  Gen3::State state;
  const Vec wanted(0.3, 0.0, -0.3);  // above every limit: scaled to z's 0.05 m/s
  for (int k = 0; k < 2000; ++k) state = gen.ToVelocity(state, wanted, kDt).next;
  EXPECT_NEAR(state.velocity(2), -0.05, 1e-12);
  EXPECT_NEAR(state.velocity(0), 0.05, 1e-12);
  EXPECT_NEAR(state.velocity(1), 0.0, 1e-12);
  EXPECT_NEAR(state.acceleration.norm(), 0.0, 1e-12);
}

TEST(TrajectoryGenerator, BadInputBrakesAndNeverGivesNaN) {
  Gen3 gen;
  ASSERT_EQ(gen.SetLimits(TipLimits()), Status::kOk);
  Gen3::State state;
  for (int k = 0; k < 200; ++k) state = gen.ToVelocity(state, Vec(0.05, 0.0, 0.0), kDt).next;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Gen3::Step bad_target = gen.ToPosition(state, Vec(nan, 0.0, 0.0), kDt);
  EXPECT_EQ(bad_target.status, Status::kNotFinite);
  EXPECT_TRUE(bad_target.braking);
  EXPECT_TRUE(bad_target.next.AllFinite());
  EXPECT_LT(bad_target.next.velocity.norm(), state.velocity.norm() + 1e-12);
  // A requested brake from a good state is not an error.
  const Gen3::Step brake = gen.Brake(state, kDt);
  EXPECT_EQ(brake.status, Status::kOk);
  EXPECT_TRUE(brake.braking);
  EXPECT_LT(brake.next.velocity.norm(), state.velocity.norm());
  Gen3::State poisoned = state;
  poisoned.velocity(1) = nan;
  const Gen3::Step bad_state = gen.ToPosition(poisoned, Vec::Zero(), kDt);
  EXPECT_EQ(bad_state.status, Status::kNotFinite);
  EXPECT_TRUE(bad_state.next.AllFinite());
  // Invalid limits are refused and the old ones kept.
  std::array<Limits, 3> broken = TipLimits();
  broken[1].jerk = 0.0;
  EXPECT_EQ(gen.SetLimits(broken), Status::kInvalidArgument);
  EXPECT_NEAR(gen.limits()[1].jerk, 4.0, 0.0);
}

}  // namespace
}  // namespace tactus::motion
