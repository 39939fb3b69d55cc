// The control core's configuration (firmware/core/controller.h): every stage's parameters,
// with the defaults matched to the Mini45 at 1 kHz and the simulated CR800 arm; Validate
// checks every part and the cross-stage bounds. Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/contact/contact_detector.h"
#include "firmware/core/contact/friction_learner.h"
#include "firmware/core/contact/solver_config.h"
#include "firmware/core/contact/wrench_conditioner.h"
#include "firmware/core/explore/explorer_config.h"
#include "firmware/core/kinematics/arm_model.h"
#include "firmware/core/motion/jerk_profile.h"
#include "firmware/core/safety/force_guard.h"
#include "firmware/core/safety/supervisor.h"
#include "firmware/core/teleop/teleop_skill.h"

namespace tactus {

using kinematics::JointVector;

struct ControllerConfig {
  kinematics::ArmModel arm = kinematics::ArmModel::Default();
  contact::SolverConfig solver;  // tool geometry, noise model, gates
  contact::ConditionerConfig conditioner;
  contact::ContactDetectorConfig detector;
  contact::FrictionLearnerConfig friction;
  explore::ExplorerConfig explorer;
  teleop::TeleopConfig teleop;  // the operator's mission (Command::kStartTeleop)
  safety::SupervisorLimits limits;
  // The force guard (safety/force_guard.h). Its latency and brake are derived on Configure:
  // latency = sensor_period_s + arm_cycle_s + arm_latency_s, the brake from `cartesian`.
  safety::ForceGuardConfig guard;
  // From a command reaching the arm to the tip moving on it: the MXT controller's delay and
  // its servo's lag (the simulated CR800: 2 cycles of 3.5 ms and a 4 ms servo; check a real
  // arm's filter setting, Mxt 1,1,<filter ms>, and add it).
  double arm_latency_s = 0.011;
  // Per Cartesian axis; the line's speed stays within the supervisor's 0.15 m/s.
  motion::Limits cartesian{0.08, 0.8, 100.0};
  // The sensor frame's orientation in the world at rest: the tool pointing down. A skill
  // tilts it by a rotation vector (world frame): R = Exp(tilt) * tool_orientation.
  Mat3 tool_orientation = Vec3(1.0, -1.0, -1.0).asDiagonal();
  // Per axis of the tilt's rotation vector (rad/s, rad/s^2, rad/s^3), which bound the tool's
  // angular velocity too. The tool turns about the tip centre, its rate capped by the force
  // guard (ForceGuard::TurnRateCap) for what the shaft may meet: at 0.5 rad/s the sensor's end
  // of a 100 mm shaft moves at 50 mm/s. The brake is the Cartesian one's at that end (0.8 m/s^2
  // and 100 m/s^3 over 0.1 m), so that a turn stops as soon as a slide does.
  motion::Limits angular{0.5, 8.0, 1000.0};
  // The largest tilt a skill may command (rad): larger ones are scaled down to it. The
  // contact solver, the gravity compensation and the world transform are checked up to it
  // (tests/unit/sim/tilted_tool_test.cc).
  double max_tilt_rad = 1.0471975511965976;  // 60 degrees
  Vec3 gravity_world{0.0, 0.0, -kStandardGravity};
  double arm_cycle_s = 0.0035;
  // rad/s per joint: a command whose step from the last one is faster than this is not sent
  // (a wrist turning over near a singularity, a joint at its limit taking another branch);
  // the supervisor latches `unreachable` and the arm holds.
  JointVector max_joint_speed = JointVector::Constant(3.0);
  double sensor_period_s = 0.001;      // one Step per sample
  std::uint32_t rezero_samples = 100;  // 0.1 s at 1 kHz
  // A sensor whose six channels repeat bit for bit this many samples in a row is stuck (a
  // sensor fault): a real sensor's noise never does that. 0 turns the check off (synthetic
  // inputs in tests); the rig's runs and tactus-fw use 10.
  std::uint32_t stuck_samples = 0;
  double force_retract_m = 0.005;    // after a force-limit trip
  double min_sliding_speed = 0.005;  // m/s along the surface to tell the solver it slides
  // The sensor's zero drift (standard deviation after 10 min, F then T; the Mini45's by
  // default): the solver weighs the wrench by its noise plus the drift since the last
  // re-zeroing.
  Vec6 drift_10min = contact::WrenchNoise::Mini45Drift10Min();

  ControllerConfig();  // filter and detector defaults matched to the Mini45 at 1 kHz
  Status Validate() const;
};

}  // namespace tactus
