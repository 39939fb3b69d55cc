// Each skill's share of the explorer's configuration (firmware/core/explore/skill_configs.h):
// the defaults give every skill a configuration it accepts, and a parameter changed in the
// explorer's reaches the skill that uses it.
#include "firmware/core/explore/skill_configs.h"

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

TEST(SkillConfigs, TheDefaultsConfigureEverySkill) {
  const ExplorerConfig c;
  ASSERT_TRUE(c.Validate() == Status::kOk);
  Escape escape;
  BackOff backoff;
  Transit transit;
  Press press;
  Follow follow;
  TopProbe top;
  PlaneSweep sweep;
  EXPECT_TRUE(escape.Configure(EscapeConfigOf(c)) == Status::kOk);
  EXPECT_TRUE(backoff.Configure(BackOffConfigOf(c)) == Status::kOk);
  EXPECT_TRUE(transit.Configure(TransitConfigOf(c)) == Status::kOk);
  EXPECT_TRUE(press.Configure(PressConfigOf(c)) == Status::kOk);
  EXPECT_TRUE(follow.Configure(FollowConfigOf(c)) == Status::kOk);
  EXPECT_TRUE(top.Configure(TopProbeConfigOf(c)) == Status::kOk);
  EXPECT_TRUE(sweep.Configure(SweepConfigOf(c)) == Status::kOk);
}

TEST(SkillConfigs, AnExplorerParameterReachesTheSkillThatUsesIt) {
  ExplorerConfig c;
  c.force_setpoint_n = 2.25;
  c.tangent_speed = 0.021;
  c.jump_settle_s = 0.3;
  c.backoff_distance = 0.017;
  c.escape_distance = 0.033;
  c.press_speed = 0.0025;
  c.top_probe_points = 7;
  c.max_plane_s = 123.0;
  const FollowConfig f = FollowConfigOf(c);
  EXPECT_NEAR(f.gains.setpoint_n, 2.25, 0.0);
  EXPECT_NEAR(f.tangent_speed, 0.021, 0.0);
  EXPECT_NEAR(f.jump_settle_s, 0.3, 0.0);
  EXPECT_NEAR(BackOffConfigOf(c).distance, 0.017, 0.0);
  EXPECT_NEAR(EscapeConfigOf(c).distance, 0.033, 0.0);
  EXPECT_NEAR(PressConfigOf(c).speed, 0.0025, 0.0);
  EXPECT_EQ(TopProbeConfigOf(c).points, 7);
  EXPECT_NEAR(SweepConfigOf(c).max_plane_s, 123.0, 0.0);
  EXPECT_NEAR(TransitConfigOf(c).force_setpoint_n, 2.25, 0.0);
}

}  // namespace
}  // namespace tactus::explore
