#include "firmware/config/robot.h"

#include <cmath>

namespace tactus::config {

Status Robot::Validate() const {
  const double values[] = {tool_mass_kg, arm_cycle_s, arm_latency_s, sensor_rate_hz, rezero_s};
  for (double v : values) {
    if (!std::isfinite(v)) return Status::kNotFinite;
  }
  if (!tool_centre_of_mass.allFinite() || !gravity_world.allFinite() ||
      !max_joint_speed.allFinite())
    return Status::kNotFinite;
  if (tool_mass_kg < 0.0 || !(arm_cycle_s > 0.0) || arm_latency_s < 0.0 ||
      !(sensor_rate_hz > 0.0) || !(rezero_s > 0.0) || stuck_samples < 1 ||
      !(max_joint_speed.minCoeff() > 0.0))
    return Status::kInvalidArgument;
  return Status::kOk;
}

ControllerConfig ControllerConfigFor(const Robot& robot, const Vec3& object_at) {
  ControllerConfig c;
  c.arm = robot.arm;
  c.solver.tool = robot.tool;
  c.arm_cycle_s = robot.arm_cycle_s;
  c.max_joint_speed = robot.max_joint_speed;
  c.sensor_period_s = 1.0 / robot.sensor_rate_hz;
  c.gravity_world = robot.gravity_world;
  // The tool's weight as a calibration finds it (`tactus calibrate`, issue 7). Re-zeroing
  // before each plane removes what is left with the bias.
  c.conditioner.gravity.mass = robot.tool_mass_kg;
  c.conditioner.gravity.mass_moment = robot.tool_mass_kg * robot.tool_centre_of_mass;
  c.rezero_samples = static_cast<std::uint32_t>(std::lround(robot.rezero_s * robot.sensor_rate_hz));
  c.stuck_samples = robot.stuck_samples;
  c.explorer.centre_guess = object_at.head<2>();
  c.explorer.planes.first_z = object_at.z() + 0.012;
  c.limits.workspace_lower =
      Vec3(object_at.x() - 0.25, object_at.y() - 0.25, object_at.z() + 0.008);
  c.limits.workspace_upper = Vec3(object_at.x() + 0.25, object_at.y() + 0.25, object_at.z() + 0.60);
  c.limits.table_z = object_at.z();  // the object stands on the table
  c.arm_latency_s = robot.arm_latency_s;
  // The table the tip must stay off: its lowest point a millimetre above.
  c.guard.floor_z = object_at.z() + robot.tool.tip_radius + 0.001;
  return c;
}

}  // namespace tactus::config
