// The supervisor: each check trips and latches, Reset clears only a healthy state, and no
// limit goes above its compiled maximum.
#include "firmware/core/safety/supervisor.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::safety {
namespace {

SupervisorInputs Healthy(std::uint64_t now) {
  SupervisorInputs in;
  in.now_ns = now;
  in.force_n = 1.5;
  in.last_ft_ns = now;
  in.last_arm_ns = now;
  in.last_link_ns = now;
  return in;
}

TEST(Supervisor, HealthyInputsDoNotTrip) {
  Supervisor s;
  ASSERT_EQ(s.SetLimits({}), Status::kOk);
  EXPECT_TRUE(s.Check(Healthy(1'000'000)) == Trip::kNone);
  MotionCheck m;
  m.position = Vec3(0.45, 0.0, 0.1);
  m.velocity = Vec3(0.05, 0.0, 0.0);
  EXPECT_TRUE(s.CheckMotion(m) == Trip::kNone);
  EXPECT_FALSE(s.tripped());
}

TEST(Supervisor, ForceLimitLatchesUntilReset) {
  Supervisor s;
  ASSERT_EQ(s.SetLimits({}), Status::kOk);
  SupervisorInputs in = Healthy(1'000'000);
  in.force_n = 10.5;
  EXPECT_TRUE(s.Check(in) == Trip::kForceLimit);
  // Latched: the force back to normal does not clear it.
  EXPECT_TRUE(s.Check(Healthy(2'000'000)) == Trip::kForceLimit);
  // Reset refuses while the cause is present.
  EXPECT_EQ(s.Reset(in), Status::kBusy);
  EXPECT_TRUE(s.tripped());
  EXPECT_EQ(s.Reset(Healthy(3'000'000)), Status::kOk);
  EXPECT_FALSE(s.tripped());
  EXPECT_EQ(s.trip_count(), 1u);
}

TEST(Supervisor, EachCheckTrips) {
  struct Case {
    Trip expected;
    SupervisorInputs in;
  };
  const std::uint64_t now = 100'000'000;
  Case cases[5] = {{Trip::kNotFinite, Healthy(now)},
                   {Trip::kSensorFault, Healthy(now)},
                   {Trip::kFtTimeout, Healthy(now)},
                   {Trip::kArmTimeout, Healthy(now)},
                   {Trip::kLinkTimeout, Healthy(now)}};
  cases[0].in.force_n = std::nan("");
  cases[1].in.sensor_fault = true;
  cases[2].in.last_ft_ns = now - 6'000'000;
  cases[3].in.last_arm_ns = now - 31'000'000;
  cases[4].in.last_link_ns = now - 60'000'000;
  for (const Case& c : cases) {
    Supervisor s;
    SupervisorLimits limits;
    limits.link_timeout_ns = 50'000'000;
    ASSERT_EQ(s.SetLimits(limits), Status::kOk);
    EXPECT_TRUE(s.Check(c.in) == c.expected);
  }
}

TEST(Supervisor, MotionChecks) {
  MotionCheck outside;
  outside.position = Vec3(0.45, 0.0, 0.001);  // below the workspace floor
  MotionCheck fast;
  fast.position = Vec3(0.45, 0.0, 0.1);
  fast.velocity = Vec3(0.2, 0.0, 0.0);
  MotionCheck hard;
  hard.position = fast.position;
  hard.acceleration = Vec3(0.0, 0.0, 2.0);
  const MotionCheck cases[3] = {outside, fast, hard};
  const Trip expected[3] = {Trip::kWorkspace, Trip::kSpeed, Trip::kAcceleration};
  for (int i = 0; i < 3; ++i) {
    Supervisor s;
    ASSERT_EQ(s.SetLimits({}), Status::kOk);
    EXPECT_TRUE(s.CheckMotion(cases[i]) == expected[i]);
  }
}

TEST(Supervisor, TheWholeToolStaysInTheWorkspaceAndOverTheTable) {
  // A tip centre well inside, and the tool checked as a capsule from it to the shaft's end.
  const ToolCapsule tool{0.010, 0.004};
  const Vec3 tip(0.45, 0.0, 0.05);
  SupervisorLimits at_table;  // the box's floor at the table: only the capsule check bites
  at_table.workspace_lower.z() = 0.0;
  at_table.table_z = 0.0;
  const auto check = [&](const Vec3& end) {
    Supervisor s;
    EXPECT_EQ(s.SetLimits(at_table), Status::kOk);
    EXPECT_EQ(s.SetTool(tool), Status::kOk);
    MotionCheck m;
    m.position = tip;
    m.has_tool_end = true;
    m.tool_end = end;
    return s.CheckMotion(m);
  };
  // Vertical, the shaft above the tip: inside.
  EXPECT_TRUE(check(tip + Vec3(0.0, 0.0, 0.10)) == Trip::kNone);
  // Tilted 60 degrees towards +x: the sensor end still inside the box.
  EXPECT_TRUE(check(tip + 0.10 * Vec3(std::sin(1.0471975511965976), 0.0,
                                      std::cos(1.0471975511965976))) == Trip::kNone);
  // Tilted so far that the shaft's end leaves the box (past its upper x, 0.75 m), though the
  // tip centre is inside.
  const Vec3 near_edge(0.70, 0.0, 0.05);
  {
    Supervisor s;
    ASSERT_EQ(s.SetLimits({}), Status::kOk);
    ASSERT_EQ(s.SetTool(tool), Status::kOk);
    MotionCheck m;
    m.position = near_edge;
    EXPECT_TRUE(s.CheckMotion(m) == Trip::kNone);  // the tip centre alone passes
    m.has_tool_end = true;
    m.tool_end = near_edge + Vec3(0.08, 0.0, 0.06);
    EXPECT_TRUE(s.CheckMotion(m) == Trip::kWorkspace);
  }
  // The shaft pointing down past the horizontal: its end 2 mm over the table, under its
  // radius: below the table.
  EXPECT_TRUE(check(Vec3(0.45, 0.098, 0.002)) == Trip::kWorkspace);
  EXPECT_TRUE(check(Vec3(0.45, 0.098, 0.005)) == Trip::kNone);
  // The tip sphere's lowest point below the table, the tip centre above the box's floor.
  {
    Supervisor s;
    SupervisorLimits limits;
    limits.workspace_lower.z() = 0.005;
    limits.table_z = 0.0;
    ASSERT_EQ(s.SetLimits(limits), Status::kOk);
    ASSERT_EQ(s.SetTool(tool), Status::kOk);
    MotionCheck m;
    m.position = Vec3(0.45, 0.0, 0.008);
    m.has_tool_end = true;
    m.tool_end = m.position + Vec3(0.0, 0.0, 0.1);
    EXPECT_TRUE(s.CheckMotion(m) == Trip::kWorkspace);
  }
  // A non-finite end trips as any non-finite motion does; a bad tool is refused.
  EXPECT_TRUE(check(Vec3(std::nan(""), 0.0, 0.1)) == Trip::kNotFinite);
  Supervisor s;
  EXPECT_EQ(s.SetTool({-0.01, 0.004}), Status::kInvalidArgument);
  EXPECT_EQ(s.SetTool({0.01, std::nan("")}), Status::kNotFinite);
  SupervisorLimits limits;
  limits.table_z = std::nan("");
  EXPECT_EQ(s.SetLimits(limits), Status::kNotFinite);
}

TEST(Supervisor, LimitsCannotExceedTheCompiledMaxima) {
  Supervisor s;
  SupervisorLimits limits;
  limits.force_limit_n = kMaxForceLimitN + 1.0;
  EXPECT_EQ(s.SetLimits(limits), Status::kInvalidArgument);
  EXPECT_NEAR(s.limits().force_limit_n, 10.0, 1e-12);  // unchanged
  limits = {};
  limits.speed_limit = kMaxSpeedLimit * 2.0;
  EXPECT_EQ(s.SetLimits(limits), Status::kInvalidArgument);
  limits = {};
  limits.workspace_upper = limits.workspace_lower;
  EXPECT_EQ(s.SetLimits(limits), Status::kInvalidArgument);
  limits = {};
  limits.force_limit_n = 5.0;  // lowering is fine
  EXPECT_EQ(s.SetLimits(limits), Status::kOk);
}

TEST(Supervisor, LatchCountsOnce) {
  Supervisor s;
  s.Latch(Trip::kArmRefused);
  s.Latch(Trip::kUnreachable);
  EXPECT_TRUE(s.trip() == Trip::kArmRefused);
  EXPECT_EQ(s.trip_count(), 1u);
}

}  // namespace
}  // namespace tactus::safety
