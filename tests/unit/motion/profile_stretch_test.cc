// One axis stretched to a prescribed duration (firmware/core/motion/profile_stretch.cc), and
// the N-axis generator's common time moved past an axis's blocked durations (issue 27,
// item 3).
#include <cmath>

#include "firmware/core/motion/jerk_profile.h"
#include "firmware/core/motion/trajectory_generator.h"
#include "tests/support/test.h"

namespace tactus::motion {
namespace {

// Issue 27's item 3, drawn by motion_bench's synchronisation count (3 of 100,000 were
// kPartial before): an axis fast and still accelerating towards a near target. Its minimum
// is 0.3326 s; slowing to a lower cruise velocity first carries it past the target for the
// durations from about 0.340 s to about 0.397 s, which no profile of the family takes.
constexpr Limits kAxis0{0.10, 0.5, 5.0};
constexpr State kFast{0.072042215534148621, 0.075065152021930065, 0.21621788495750049};
constexpr double kNear = 0.088586470396722017;

void ExpectStretched(const Profile& p, double duration) {
  EXPECT_NEAR(p.duration(), duration, 1e-9);
  const State end = p.End();
  EXPECT_NEAR(end.position, kNear, 1e-12);
  EXPECT_NEAR(end.velocity, 0.0, 1e-12);
  EXPECT_NEAR(end.acceleration, 0.0, 1e-12);
  EXPECT_LE(p.PeakVelocity(), kAxis0.velocity * (1.0 + 1e-12));
  EXPECT_LE(p.PeakAcceleration(), kAxis0.acceleration * (1.0 + 1e-12));
}

TEST(ProfileStretch, ADurationPastTheBlockedOnesIsFoundAndTaken) {
  const Profile fastest = Profile::ToPosition(kFast, kNear, kAxis0).value();
  EXPECT_NEAR(fastest.duration(), 0.332637, 1e-6);
  Profile p, scratch;
  // Inside the blocked durations: refused, and the next one that is not is found.
  EXPECT_EQ(Profile::PlanPositionIn(kFast, kNear, kAxis0, 0.36, fastest, Profile::kNoHint, p),
            Status::kInvalidArgument);
  const double next = Profile::NextStretch(kFast, kNear, kAxis0, fastest, 0.36, scratch);
  EXPECT_GT(next, 0.3965);
  EXPECT_LT(next, 0.3971);
  ASSERT_EQ(Profile::PlanPositionIn(kFast, kNear, kAxis0, next, fastest, Profile::kNoHint, p),
            Status::kOk);
  ExpectStretched(p, next);
  // Just below it is still blocked.
  EXPECT_EQ(
      Profile::PlanPositionIn(kFast, kNear, kAxis0, next - 1e-4, fastest, Profile::kNoHint, p),
      Status::kInvalidArgument);
  // A duration that can be taken is its own answer, before the blocked ones and after.
  EXPECT_EQ(Profile::NextStretch(kFast, kNear, kAxis0, fastest, 0.335, scratch), 0.335);
  EXPECT_EQ(Profile::NextStretch(kFast, kNear, kAxis0, fastest, 0.5, scratch), 0.5);
  for (double d : {0.335, 0.5, 2.0}) {
    ASSERT_EQ(Profile::PlanPositionIn(kFast, kNear, kAxis0, d, fastest, Profile::kNoHint, p),
              Status::kOk);
    ExpectStretched(p, d);
  }
}

TEST(ProfileStretch, TheGeneratorsCommonTimeMovesPastABlockedAxis) {
  using Gen3 = TrajectoryGenerator<3>;
  using Vec = Gen3::Vec;
  Gen3 gen;
  ASSERT_EQ(gen.SetLimits({kAxis0, Limits{0.08, 0.4, 4.0}, Limits{0.05, 0.3, 3.0}}), Status::kOk);
  Gen3::State s;
  s.position = Vec(kFast.position, -0.022637018366239017, 0.081087033111558682);
  s.velocity = Vec(kFast.velocity, 0.053624595051793358, -0.036157254679756404);
  s.acceleration = Vec(kFast.acceleration, 0.017637442174852146, -0.074879195946557245);
  const Vec target(kNear, -0.01299495434574735, 0.068942140101759725);
  constexpr double kDt = 0.001;
  const Gen3::Step first = gen.ToPosition(s, target, kDt);
  // The slowest axis's minimum (0.3897 s) is blocked for the first axis: every axis takes
  // the end of its blocked durations instead, none on its own time.
  EXPECT_EQ(first.sync, Sync::kTime);
  EXPECT_GT(first.remaining_s, 0.3965);
  EXPECT_LT(first.remaining_s, 0.3971);
  // Followed to the end (the kept plan): every axis arrives then, at rest.
  const int cycles = static_cast<int>(std::ceil(first.remaining_s / kDt - 1e-9));
  Gen3::State state = first.next;
  for (int cycle = 1; cycle < cycles; ++cycle) {
    if (cycle == cycles - 3) {
      for (int i = 0; i < 3; ++i) EXPECT_GT(std::fabs(state.position(i) - target(i)), 1e-12);
    }
    state = gen.ToPosition(state, target, kDt).next;
  }
  EXPECT_LT((state.position - target).norm(), 1e-9);
  EXPECT_LT(state.velocity.norm(), 1e-9);
}

}  // namespace
}  // namespace tactus::motion
