#include "hal/sim/rig_loop.h"

#include <cmath>

namespace tactus::sim {

RigConfig DefaultRigConfig(std::uint64_t seed) {
  RigConfig rig;
  rig.sensor.seed = seed;
  rig.arm.seed = seed * 0x9E3779B97F4A7C15ull + 1;
  return rig;
}

ControllerConfig DefaultControllerConfig(const RigConfig& rig, const Scene& scene) {
  ControllerConfig c;
  c.arm = rig.arm.model;
  c.solver.tool = rig.tool;
  c.arm_cycle_s = rig.arm.cycle_s;
  c.sensor_period_s = 1.0 / rig.sensor.rate_hz;
  c.gravity_world = rig.gravity_world;
  // The tool's weight as a calibration finds it (`tactus calibrate`, issue 7): here the
  // rig's nominal probe. Re-zeroing before each plane removes what is left with the bias.
  c.conditioner.gravity.mass = rig.tool_mass_kg;
  c.conditioner.gravity.mass_moment = rig.tool_mass_kg * rig.tool_centre_of_mass;
  c.rezero_samples = static_cast<std::uint32_t>(std::lround(0.1 * rig.sensor.rate_hz));
  c.stuck_samples = 10;  // the rig's sensor has the Mini45's noise
  // Where the object is expected: the placement's position (the paper places the tip near
  // the object by hand).
  const Vec3 at = scene.world_from_object().translation();
  c.explorer.centre_guess = at.head<2>();
  c.explorer.planes.first_z = at.z() + 0.012;
  c.limits.workspace_lower = Vec3(at.x() - 0.25, at.y() - 0.25, at.z() + 0.008);
  c.limits.workspace_upper = Vec3(at.x() + 0.25, at.y() + 0.25, at.z() + 0.60);
  // The arm's latency as the simulated one has it, and the table the tip must stay off (its
  // lowest point a millimetre above).
  c.arm_latency_s = rig.arm.delay_cycles * rig.arm.cycle_s + rig.arm.servo_time_constant_s;
  c.guard.floor_z = at.z() + rig.tool.tip_radius + 0.001;
  return c;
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

ControllerInputs StepRig(Rig& rig, bool start, Status arm_status) {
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

ControllerOutputs StepRigAndController(Rig& rig, Controller& controller, bool start,
                                       Status& arm_status, std::uint64_t (*counter)(),
                                       std::uint64_t* cost) {
  const ControllerInputs in = StepRig(rig, start, arm_status);
  const std::uint64_t before = counter != nullptr ? counter() : 0;
  ControllerOutputs out = controller.Step(in);
  if (counter != nullptr && cost != nullptr) *cost = counter() - before;
  arm_status = out.arm_command_valid ? rig.CommandJoints(out.arm_command) : Status::kOk;
  return out;
}

}  // namespace tactus::sim
