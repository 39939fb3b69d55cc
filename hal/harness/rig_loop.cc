#include "hal/harness/rig_loop.h"

#include <cmath>

namespace tactus::harness {

sim::RigConfig DefaultRigConfig(std::uint64_t seed) { return RigConfigFor(config::Robot(), seed); }

sim::RigConfig RigConfigFor(const config::Robot& robot, std::uint64_t seed) {
  sim::RigConfig rig;
  rig.sensor.seed = seed;
  rig.arm.seed = seed * 0x9E3779B97F4A7C15ull + 1;
  rig.arm.model = robot.arm;
  rig.arm.cycle_s = robot.arm_cycle_s;
  rig.arm.max_velocity = robot.max_joint_speed;
  rig.sensor.rate_hz = robot.sensor_rate_hz;
  rig.sensor.noise = robot.sensor_noise;
  rig.sensor.drift_10min = robot.sensor_drift_10min;
  rig.sensor.range = robot.sensor_range;
  rig.tool = robot.tool;
  rig.tool_mass_kg = robot.tool_mass_kg;
  rig.tool_centre_of_mass = robot.tool_centre_of_mass;
  rig.gravity_world = robot.gravity_world;
  return rig;
}

config::Robot RobotOf(const sim::RigConfig& rig, const config::Robot& base) {
  config::Robot robot = base;
  robot.arm = rig.arm.model;
  robot.tool = rig.tool;
  // The tool's weight as a calibration finds it (`tactus calibrate`, issue 7): here the
  // rig's nominal probe.
  robot.tool_mass_kg = rig.tool_mass_kg;
  robot.tool_centre_of_mass = rig.tool_centre_of_mass;
  robot.arm_cycle_s = rig.arm.cycle_s;
  // The arm's latency as the simulated one has it.
  robot.arm_latency_s = rig.arm.delay_cycles * rig.arm.cycle_s + rig.arm.servo_time_constant_s;
  robot.sensor_rate_hz = rig.sensor.rate_hz;
  robot.sensor_noise = rig.sensor.noise;
  robot.sensor_drift_10min = rig.sensor.drift_10min;
  robot.sensor_range = rig.sensor.range;
  robot.gravity_world = rig.gravity_world;
  return robot;
}

ControllerConfig DefaultControllerConfig(const sim::RigConfig& rig, const sim::Scene& scene,
                                         const config::Settings& settings) {
  config::Settings s = settings;
  s.robot = RobotOf(rig, settings.robot);
  return config::ControllerConfigFor(s, scene.world_from_object().translation());
}

Result<kinematics::JointVector> StartJoints(const Controller& controller) {
  const explore::ExplorerConfig& ec = controller.config().explorer;
  const Eigen::Vector2d start_xy =
      ec.centre_guess +
      ec.search_radius * Eigen::Vector2d(std::cos(ec.start_azimuth), std::sin(ec.start_azimuth));
  const Vec3 home(start_xy.x(), start_xy.y(), ec.safe_z);
  kinematics::JointVector seed_q;
  seed_q << std::atan2(home.y(), home.x()), 0.3, 1.8, 0.0, 1.0, 0.0;
  return controller.JointsForTip(home, seed_q);
}

ControllerInputs StepRig(sim::Rig& rig, bool start, Status arm_status) {
  const Status sample = rig.Step();
  ControllerInputs in;
  in.now_ns = rig.now_ns();
  in.ft_new = sample == Status::kOk;
  in.ft_raw = rig.sample().raw;
  in.ft_device_status = rig.sample().device_status;
  in.joints_new = rig.ArmCycleDue() || start;
  if (in.joints_new) in.joints = rig.JointFeedback();
  in.arm_cycle = rig.ArmCycleDue();
  in.arm_status = arm_status;
  in.command = start ? Command::kStart : Command::kNone;
  return in;
}

ControllerOutputs StepRigAndController(sim::Rig& rig, Controller& controller, bool start,
                                       Status& arm_status, std::uint64_t (*counter)(),
                                       std::uint64_t* cost) {
  const ControllerInputs in = StepRig(rig, start, arm_status);
  const std::uint64_t before = counter != nullptr ? counter() : 0;
  ControllerOutputs out = controller.Step(in);
  if (counter != nullptr && cost != nullptr) *cost = counter() - before;
  arm_status = out.arm_command_valid ? rig.CommandJoints(out.arm_command) : Status::kOk;
  return out;
}

}  // namespace tactus::harness
