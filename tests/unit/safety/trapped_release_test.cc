// The release after a trapped stop (firmware/core/safety/trapped_release.h): once the brake
// has stopped the tool still pressed, along the force, slowly, until the force is faint, the
// travel used up, or the force grows; a faint stop is left as it is; it runs once a stop.
#include "firmware/core/safety/trapped_release.h"

#include "tests/support/test.h"

namespace tactus::safety {
namespace {

const Vec3 kTip(0.40, 0.0, 0.05);

TEST(TrappedRelease, BeginsAtRestAndEasesOffAlongTheForceUntilItIsFaint) {
  TrappedRelease r;
  // Still braking: it waits.
  EXPECT_NEAR(r.Update(kTip, Vec3(-3.0, 0.0, 0.0), false).norm(), 0.0, 0.0);
  EXPECT_FALSE(r.active());
  const Vec3 v = r.Update(kTip, Vec3(-3.0, 0.0, 0.0), true);
  ASSERT_TRUE(r.active());
  EXPECT_NEAR((v - Vec3(-TrappedRelease::kSpeed, 0.0, 0.0)).norm(), 0.0, 1e-15);
  // The force's direction turns as one contact falls: the release follows it (moving now).
  const Vec3 w = r.Update(kTip + Vec3(-0.001, 0.0, 0.0), Vec3(0.0, 0.0, 2.0), false);
  EXPECT_NEAR((w - Vec3(0.0, 0.0, TrappedRelease::kSpeed)).norm(), 0.0, 1e-15);
  // Faint: it holds, for good.
  EXPECT_NEAR(r.Update(kTip, Vec3(0.0, 0.0, 0.2), false).norm(), 0.0, 0.0);
  EXPECT_FALSE(r.active());
  EXPECT_NEAR(r.Update(kTip, Vec3(0.0, 0.0, 3.0), true).norm(), 0.0, 0.0);
  EXPECT_FALSE(r.active());
  // A reset: the next stop may release again.
  r.Clear();
  EXPECT_GT(r.Update(kTip, Vec3(0.0, 0.0, 3.0), true).norm(), 0.0);
}

TEST(TrappedRelease, HoldsWhenTheForceGrowsOrTheTravelIsUsedUp) {
  TrappedRelease r;
  ASSERT_GT(r.Update(kTip, Vec3(0.0, 2.0, 0.0), true).norm(), 0.0);
  EXPECT_GT(r.Update(kTip, Vec3(0.0, 2.1, 0.0), false).norm(), 0.0);  // within the rise allowed
  EXPECT_NEAR(r.Update(kTip, Vec3(0.0, 2.0 + TrappedRelease::kRiseN + 0.01, 0.0), false).norm(),
              0.0, 0.0);
  EXPECT_FALSE(r.active());
  r.Clear();
  ASSERT_GT(r.Update(kTip, Vec3(0.0, 2.0, 0.0), true).norm(), 0.0);
  EXPECT_GT(
      r.Update(kTip + Vec3(0.0, 0.9 * TrappedRelease::kMaxTravel, 0.0), Vec3(0.0, 1.5, 0.0), false)
          .norm(),
      0.0);
  EXPECT_NEAR(
      r.Update(kTip + Vec3(0.0, TrappedRelease::kMaxTravel, 0.0), Vec3(0.0, 1.5, 0.0), false)
          .norm(),
      0.0, 0.0);
  EXPECT_FALSE(r.active());
}

TEST(TrappedRelease, AFaintStopIsLeftAsItIs) {
  TrappedRelease r;
  EXPECT_NEAR(r.Update(kTip, Vec3(0.0, 0.0, 0.9 * TrappedRelease::kStartForceN), true).norm(), 0.0,
              0.0);
  EXPECT_FALSE(r.active());
  // Pressed on later (while held), it begins then.
  EXPECT_GT(r.Update(kTip, Vec3(0.0, 0.0, 1.5), true).norm(), 0.0);
}

}  // namespace
}  // namespace tactus::safety
