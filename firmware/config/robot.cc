#include "firmware/config/robot.h"

#include <cmath>

#include "firmware/config/parameters.h"

namespace tactus::config {

Status Robot::Validate() const {
  const double values[] = {tool_mass_kg, arm_cycle_s, arm_latency_s, sensor_rate_hz, rezero_s};
  for (double v : values) {
    if (!std::isfinite(v)) return Status::kNotFinite;
  }
  if (!tool_centre_of_mass.allFinite() || !gravity_world.allFinite() ||
      !max_joint_speed.allFinite() || !sensor_drift_10min.allFinite() || !sensor_range.allFinite())
    return Status::kNotFinite;
  if (tool_mass_kg < 0.0 || !(arm_cycle_s > 0.0) || arm_latency_s < 0.0 ||
      !(sensor_rate_hz > 0.0) || !(rezero_s > 0.0) || stuck_samples < 1 ||
      !(max_joint_speed.minCoeff() > 0.0) || !sensor_noise.Valid() ||
      sensor_drift_10min.minCoeff() < 0.0 || !(sensor_range.minCoeff() > 0.0))
    return Status::kInvalidArgument;
  return Status::kOk;
}

void DescribeToolAndSensor(const Robot& robot, contact::SolverConfig& solver) {
  solver.tool = robot.tool;
  solver.noise = robot.sensor_noise;
  solver.range = robot.sensor_range;
}

ControllerConfig ControllerConfigFor(const Robot& robot, const Vec3& object_at) {
  Settings settings;
  settings.robot = robot;
  return ControllerConfigFor(settings, object_at);
}

}  // namespace tactus::config
