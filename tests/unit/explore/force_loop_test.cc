// The follow's force loop (firmware/core/explore/force_loop.h): its PI law, the gain
// schedule on stiff contacts, the windup bound, and the loop closed on a spring contact.
#include "firmware/core/explore/force_loop.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr double kDt = 0.0035;  // s, the explorer's cycle

TEST(ForceLoop, ProportionalOnTheErrorAndScheduledDownOnStiffContacts) {
  ForceLoop loop;
  // 0.5 N over the 1.5 N setpoint at 2,000 N/m (below the reference): Kp e, backing out.
  EXPECT_NEAR(loop.Update(2.0, 0.0, 2000.0), 0.004 * 0.5, 1e-15);
  EXPECT_NEAR(loop.error(), 0.5, 1e-15);
  // Twice the reference stiffness: both gains halve.
  loop.Reset();
  EXPECT_NEAR(loop.Update(2.0, 0.0, 8000.0), 0.5 * 0.004 * 0.5, 1e-15);
  // Under the setpoint it presses in (negative: along the inward normal).
  loop.Reset();
  EXPECT_LT(loop.Update(1.0, 0.0, 2000.0), 0.0);
}

TEST(ForceLoop, TheIntegralIsBoundedByTheWindupSpeed) {
  ForceLoop loop;
  for (int i = 0; i < 100000; ++i) loop.Update(0.0, kDt, 1000.0);  // no contact at all
  EXPECT_NEAR(0.02 * loop.integral(), -ForceLoop::kWindupSpeed, 1e-15);
  // It comes back as soon as the error changes sign.
  const double before = loop.integral();
  loop.Update(3.0, kDt, 1000.0);
  EXPECT_GT(loop.integral(), before);
}

TEST(ForceLoop, TheTangentSlowsFarFromTheSetpoint) {
  ForceLoop loop;
  loop.Update(1.5, kDt, 2000.0);
  EXPECT_NEAR(loop.TangentShare(), 1.0, 1e-15);
  loop.Update(1.5 + 0.75, kDt, 2000.0);  // half the setpoint off: half the speed
  EXPECT_NEAR(loop.TangentShare(), 0.5, 1e-12);
  loop.Update(0.0, kDt, 2000.0);  // contact lost: the least share, never zero
  EXPECT_NEAR(loop.TangentShare(), ForceLoop::kLeastTangentShare, 1e-15);
}

TEST(ForceLoop, HeightSpeedIsProportionalThenCapped) {
  EXPECT_NEAR(ForceLoop::HeightSpeed(0.0501, 0.05), 0.0001 / ForceLoop::kHeightTimeS, 1e-12);
  EXPECT_EQ(ForceLoop::HeightSpeed(0.10, 0.05), ForceLoop::kMaxHeightSpeed);
  EXPECT_EQ(ForceLoop::HeightSpeed(0.0, 0.05), -ForceLoop::kMaxHeightSpeed);
}

// Closed on a spring (F = k depth) whose surface recedes at a steady speed (a curve turning
// away from the tip): the proportional part alone would leave a steady error of
// v / (Kp s); the integral removes it.
double SteadyError(double recede_speed, double stiffness, bool integral) {
  ForceLoopGains gains;
  if (!integral) gains.integral = 1e-12;  // the windup bound keeps its share negligible
  ForceLoop loop(gains);
  // The object fills x >= surface; the tip starts 0.5 mm into it; its outward normal is -x.
  double tip = 0.0, surface = -0.0005;
  double force = 0.0;
  for (int i = 0; i < 20000; ++i) {
    force = std::fmax(0.0, stiffness * (tip - surface));
    tip -= loop.Update(force, kDt, stiffness) * kDt;
    surface += recede_speed * kDt;
  }
  return force - gains.setpoint_n;
}

TEST(ForceLoop, ClosedOnASpringItHoldsTheSetpointAsTheSurfaceRecedes) {
  const double stiffnesses[] = {1000.0, 4000.0, 8000.0};
  for (double k : stiffnesses) {
    EXPECT_NEAR(SteadyError(0.0, k, true), 0.0, 1e-6) << k;
    EXPECT_NEAR(SteadyError(0.002, k, true), 0.0, 1e-3) << k;
    // Without the integral the 2 mm/s recession leaves v / (Kp min(1, k_ref / k)) behind.
    const double expected = -0.002 / (0.004 * std::fmin(1.0, 4000.0 / k));
    EXPECT_NEAR(SteadyError(0.002, k, false), expected, 0.02) << k;
  }
}

}  // namespace
}  // namespace tactus::explore
