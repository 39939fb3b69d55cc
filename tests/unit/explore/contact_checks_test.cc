// The checks the contact states share (firmware/core/explore/contact_checks.h): an off-tip
// wrench and an undercut each end a touch only when they last, and a break starts the count
// again.
#include "firmware/core/explore/contact_checks.h"

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

TEST(OffTipCheck, NeedsItsCyclesInARowOfAnOffTipOrInconsistentWrench) {
  OffTipCheck c;
  for (int i = 1; i < OffTipCheck::kCycles; ++i) EXPECT_FALSE(c.Update(true, Status::kOffTip));
  EXPECT_FALSE(c.Update(true, Status::kOk));  // one solved cycle: the count starts again
  for (int i = 1; i < OffTipCheck::kCycles; ++i)
    EXPECT_FALSE(c.Update(true, Status::kInconsistent));
  EXPECT_TRUE(c.Update(true, Status::kOffTip));
  c.Reset();
  EXPECT_FALSE(c.Update(true, Status::kOffTip));
  // Out of contact, nothing is off the tip.
  OffTipCheck free;
  for (int i = 0; i < 3 * OffTipCheck::kCycles; ++i)
    EXPECT_FALSE(free.Update(false, Status::kOffTip));
}

TEST(UndercutCheck, WantsThreeTimesTheCyclesUntilTheFollowHasSettled) {
  UndercutCheck c;
  c.Configure(4, 0.10);
  int cycles = 0;
  while (!c.Update(true, 0.2, false) && cycles < 100) ++cycles;
  EXPECT_EQ(cycles + 1, UndercutCheck::kUnsettledFactor * 4);
  // It fired and starts again; settled, four cycles do.
  for (int i = 1; i < 4; ++i) EXPECT_FALSE(c.Update(true, 0.2, true));
  EXPECT_TRUE(c.Update(true, 0.2, true));
}

TEST(UndercutCheck, ANormalAtTheThresholdOrAContactNotJudgedBreaksTheCount) {
  UndercutCheck c;
  c.Configure(3, 0.10);
  EXPECT_FALSE(c.Update(true, 0.2, true));
  EXPECT_FALSE(c.Update(true, 0.2, true));
  EXPECT_FALSE(c.Update(true, 0.10, true));  // not above the threshold
  EXPECT_FALSE(c.Update(true, 0.2, true));
  EXPECT_FALSE(c.Update(false, 0.9, true));  // not judged (a faint or unsolved contact)
  EXPECT_FALSE(c.Update(true, 0.2, true));
  EXPECT_FALSE(c.Update(true, 0.2, true));
  EXPECT_TRUE(c.Update(true, 0.2, true));
}

}  // namespace
}  // namespace tactus::explore
