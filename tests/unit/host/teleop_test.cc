// Teleoperation with the simulated Omni: the clutch, the feedback, its clipping and the
// staleness cut-off, and the contacts it records.
#include "host/teleop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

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
    EXPECT_LT(c.surface_error, 1.5e-3)  // on the bottle, give of 0.8 mm included
        << "at " << c.t_s << " s, " << c.normal_force << " N";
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

TEST(Teleop, TheCoresForceGuardHoldsTheTipBack) {
  TeleopOptions o;
  o.max_contact_force_n = 1.0;  // below the demonstration's 1.6 N press
  TeleopResult r;
  ASSERT_EQ(RunTeleop(o, DemoStylusScript(o), r), "");
  EXPECT_GT(r.held_steps, 0u);
  EXPECT_EQ(r.trip, safety::Trip::kNone);
  // The core's guard slows the tip so that it stops below the stop force (where the host's
  // old soft guard, a few arm cycles behind, let 1.45 N through).
  EXPECT_LT(r.max_contact_force, 1.15);
  TeleopOptions nominal;
  TeleopResult pressed;
  ASSERT_EQ(RunTeleop(nominal, DemoStylusScript(nominal), pressed), "");
  EXPECT_GT(pressed.max_contact_force, 1.5);
  EXPECT_LT(pressed.max_contact_force, nominal.max_contact_force_n);
}

TEST(Teleop, TheSupervisorTripsAndTheTipStaysStopped) {
  // The hard limit under the demonstration's press: the core trips, backs off along the force
  // and ignores the stylus from then on (a latched stop, as in exploration).
  TeleopOptions o;
  o.force_limit_n = 1.0;
  TeleopResult r;
  ASSERT_EQ(RunTeleop(o, DemoStylusScript(o), r), "");
  EXPECT_EQ(r.trip, safety::Trip::kForceLimit);
  EXPECT_LT(r.max_contact_force, 1.6);
  // The first touch only: after the trip no contact is made again.
  ASSERT_FALSE(r.contacts.empty());
  for (const TeleopContact& c : r.contacts) EXPECT_NEAR(c.point.z(), 0.040, 0.004) << c.t_s;
  // No feedback once stopped.
  const double tripped_at = r.contacts.back().t_s;
  for (const FeedbackRow& f : r.feedback) {
    if (f.t_s > tripped_at + 0.05) {
      EXPECT_EQ(f.rendered.norm(), 0.0) << f.t_s;
    }
  }
}

TEST(Teleop, RefusesAHardLimitAboveTheCompiledMaximum) {
  TeleopOptions o;
  o.force_limit_n = 25.0;
  TeleopResult r;
  EXPECT_NE(RunTeleop(o, DemoStylusScript(o), r), "");
}

TEST(Teleop, TheToolTurnsAsTheStylusTurns) {
  // No turn: pointing down.
  const Vec3 none = TiltFromStylus(Quat::Identity(), Quat::Identity(), Vec3(0.0, 0.2, 0.0));
  EXPECT_NEAR((none - Vec3(0.0, 0.2, 0.0)).norm(), 0.0, 1e-12);
  // The stylus turned 0.3 rad about the device's +z (towards the operator, the world's -x):
  // the tool turns 0.3 rad about the world's -x.
  const Quat turned(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const Vec3 t = TiltFromStylus(Quat::Identity(), turned, Vec3::Zero());
  EXPECT_NEAR((t - Vec3(-0.3, 0.0, 0.0)).norm(), 0.0, 1e-12);
  // From where the clutch closed: the same turn from a stylus already turned.
  const Quat anchor(Eigen::AngleAxisd(0.5, Vec3::UnitY()));
  const Vec3 again = TiltFromStylus(anchor, turned * anchor, Vec3::Zero());
  EXPECT_NEAR((again - t).norm(), 0.0, 1e-12);
}

TEST(Teleop, TheDemonstrationWithTheStylusTurnedLeansTheToolAndItsContactsStayRight) {
  // The demonstration with the stylus rolled 15 degrees about the device's z (the tool leans
  // sideways, along the bottle's side) over its first touch's approach, then held.
  TeleopOptions o;
  std::vector<hal::StylusSample> stylus = DemoStylusScript(o);
  constexpr double kRoll = 15.0 * 3.14159265358979323846 / 180.0;
  for (std::size_t i = 0; i < stylus.size(); ++i) {
    const double share = std::min(1.0, std::max(0.0, (static_cast<double>(i) - 300.0) / 1500.0));
    stylus[i].orientation = Quat(Eigen::AngleAxisd(share * kRoll, Vec3::UnitZ()));
  }
  TeleopResult r;
  ASSERT_EQ(RunTeleop(o, stylus, r), "");
  EXPECT_EQ(r.trip, safety::Trip::kNone);
  EXPECT_NEAR(r.max_tilt_rad, kRoll, 0.01);
  ASSERT_GT(r.contacts.size(), 300u);
  for (const TeleopContact& c : r.contacts) {
    EXPECT_LT(c.surface_error, 1.5e-3) << "at " << c.t_s << " s, " << c.normal_force << " N";
  }
  // Upright: the same stylus leaves the tool pointing down.
  o.follow_orientation = false;
  TeleopResult upright;
  ASSERT_EQ(RunTeleop(o, stylus, upright), "");
  EXPECT_LT(upright.max_tilt_rad, 0.01);
}

}  // namespace
}  // namespace tactus::host
