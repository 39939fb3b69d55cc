// The robot's description (firmware/config/robot.h): validated, turned into the controller's
// configuration around where the object is expected, and the simulated rig's defaults are
// the robot's, so that tactus-fw on the default robot runs what the simulator was tested on.
#include "firmware/config/robot.h"

#include <cmath>

#include "hal/harness/rig_loop.h"
#include "tests/support/test.h"

namespace tactus::config {
namespace {

TEST(Robot, RefusesABadDescription) {
  Robot r;
  EXPECT_EQ(r.Validate(), Status::kOk);
  r.sensor_rate_hz = 0.0;
  EXPECT_EQ(r.Validate(), Status::kInvalidArgument);
  r = Robot();
  r.tool_mass_kg = -0.01;
  EXPECT_EQ(r.Validate(), Status::kInvalidArgument);
  r = Robot();
  r.arm_latency_s = std::nan("");
  EXPECT_EQ(r.Validate(), Status::kNotFinite);
  r = Robot();
  r.tool_centre_of_mass.x() = std::nan("");
  EXPECT_EQ(r.Validate(), Status::kNotFinite);
  r = Robot();
  r.stuck_samples = 0;
  EXPECT_EQ(r.Validate(), Status::kInvalidArgument);
}

TEST(Robot, TheControllerIsConfiguredAroundTheObject) {
  Robot r;
  r.tool.tip_radius = 0.006;
  r.sensor_rate_hz = 500.0;
  r.tool_mass_kg = 0.1;
  const ControllerConfig c = ControllerConfigFor(r, Vec3(0.40, 0.05, 0.02));
  EXPECT_EQ(c.Validate(), Status::kOk);
  EXPECT_EQ(c.solver.tool.tip_radius, 0.006);
  EXPECT_NEAR(c.sensor_period_s, 0.002, 1e-15);
  EXPECT_EQ(c.rezero_samples, 50u);  // 0.1 s at 500 Hz
  EXPECT_NEAR(c.conditioner.gravity.mass_moment.z(), 0.1 * 0.050, 1e-15);
  EXPECT_NEAR(c.explorer.centre_guess.x(), 0.40, 1e-15);
  EXPECT_NEAR(c.explorer.centre_guess.y(), 0.05, 1e-15);
  EXPECT_NEAR(c.explorer.planes.first_z, 0.028, 1e-15);       // the tip 2 mm above the base
  EXPECT_NEAR(c.guard.floor_z, 0.02 + 0.006 + 0.001, 1e-15);  // the table, the tip, 1 mm
  EXPECT_LT(c.limits.workspace_lower.z(), c.explorer.planes.first_z);
  EXPECT_GT(c.limits.workspace_upper.z(), c.explorer.safe_z);
}

TEST(Robot, TheSimulatedRigIsTheDefaultRobot) {
  // Bit for bit: a simulator default that drifts from the robot's fails here, instead of
  // changing silently what one of them runs.
  const Robot robot;
  const Robot sim = harness::RobotOf(harness::DefaultRigConfig(1));
  EXPECT_EQ(sim.arm_cycle_s, robot.arm_cycle_s);
  EXPECT_EQ(sim.arm_latency_s, robot.arm_latency_s);
  EXPECT_EQ(sim.sensor_rate_hz, robot.sensor_rate_hz);
  EXPECT_EQ(sim.tool_mass_kg, robot.tool_mass_kg);
  EXPECT_TRUE(sim.tool_centre_of_mass == robot.tool_centre_of_mass);
  EXPECT_TRUE(sim.gravity_world == robot.gravity_world);
  EXPECT_TRUE(sim.tool.tip_centre == robot.tool.tip_centre);
  EXPECT_EQ(sim.tool.tip_radius, robot.tool.tip_radius);
  EXPECT_EQ(sim.tool.shaft_radius, robot.tool.shaft_radius);
  for (int j = 0; j < kinematics::kJoints; ++j) {
    const auto i = static_cast<std::size_t>(j);
    EXPECT_TRUE(sim.arm.joints[i].axis == robot.arm.joints[i].axis);
    EXPECT_TRUE(sim.arm.joints[i].origin == robot.arm.joints[i].origin);
    EXPECT_EQ(sim.arm.joints[i].lower, robot.arm.joints[i].lower);
    EXPECT_EQ(sim.arm.joints[i].upper, robot.arm.joints[i].upper);
  }
}

}  // namespace
}  // namespace tactus::config
