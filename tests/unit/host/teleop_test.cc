// Teleoperation with the simulated Omni: the clutch, the feedback, its clipping and the
// staleness cut-off, and the contacts it records.
#include "host/teleop.h"

#include <gtest/gtest.h>

namespace tactus::host {
namespace {

TEST(Teleop, TheDemonstrationTouchesThreeHeightsWithFeedbackThatStopsWhenStale) {
  TeleopOptions o;
  TeleopResult r;
  ASSERT_EQ(RunTeleop(o, DemoStylusScript(o), r), "");
  ASSERT_GT(r.contacts.size(), 300u);
  // The clutch: released between touches, the stylus goes back to its centre and the tip
  // holds, so the three touches are at three heights (40, 70, 100 mm above the table).
  int at[3] = {0, 0, 0};
  for (const TeleopContact& c : r.contacts) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(c.point.z() - (0.040 + 0.030 * k)) < 0.003) ++at[k];
    }
    EXPECT_LT(c.surface_error, 1.5e-3);  // on the bottle, give of 0.8 mm included
  }
  for (int n : at) EXPECT_GT(n, 80);
  // The feedback is the contact force (scale 1), under the Omni's limit, and nothing while
  // the stream is stale (the 0.3 s gap mid-touch, and before the first sample).
  EXPECT_NEAR(r.max_feedback, r.max_contact_force, 0.15 * r.max_contact_force);
  EXPECT_GT(r.stale_steps, 250u);
  EXPECT_EQ(r.stale_max_rendered, 0.0);
  bool felt_before_gap = false;
  for (const FeedbackRow& f : r.feedback) {
    if (!f.stale && f.rendered.norm() > 1.0) felt_before_gap = true;
    if (f.stale) {
      EXPECT_EQ(f.rendered.norm(), 0.0) << f.t_s;
    }
  }
  EXPECT_TRUE(felt_before_gap);
}

TEST(Teleop, FeedbackIsClippedToTheOmnisMaximum) {
  TeleopOptions o;
  o.force_scale = 5.0;
  TeleopResult r;
  ASSERT_EQ(RunTeleop(o, DemoStylusScript(o), r), "");
  EXPECT_GT(r.max_contact_force * 5.0, 3.3);
  EXPECT_LE(r.max_feedback, 3.3 + 1e-12);
  EXPECT_GT(r.max_feedback, 3.2);
}

TEST(Teleop, TheForceLimitHoldsTheTipBack) {
  TeleopOptions o;
  o.max_contact_force_n = 1.0;  // below the demonstration's 1.6 N press
  TeleopResult r;
  ASSERT_EQ(RunTeleop(o, DemoStylusScript(o), r), "");
  EXPECT_GT(r.held_steps, 0u);
  // A soft guard on the host (it acts on the measured force, a few arm cycles behind the
  // tip): within 1.45 N of a 1 N limit, where the unguarded demonstration reaches 1.75 N.
  EXPECT_LT(r.max_contact_force, 1.45);
  TeleopOptions free;
  TeleopResult unguarded;
  ASSERT_EQ(RunTeleop(free, DemoStylusScript(free), unguarded), "");
  EXPECT_GT(unguarded.max_contact_force, 1.6);
}

}  // namespace
}  // namespace tactus::host
