// The simulated MELFA arm under real-time external control (MXT, REFERENCE.md section 4).
//
// Each MXT cycle (3.5 ms on a CR800, 7.11 ms on a CR750) the controller sends one joint
// target. The rig answers as the robot controller would: a target outside the joint limits,
// non-finite, or a jump the joints could not make within a cycle at their speed limits is
// refused (a status, and the arm holds its last accepted target). Accepted targets take
// effect `delay_cycles` later (the controller's filter and its communication), then each
// joint servos to its target with a first-order time constant, within its speed and
// acceleration limits. Feedback is the joint angles (with optional encoder noise) and the
// flange pose.
#pragma once

#include <array>
#include <cstdint>

#include "common/random.h"
#include "common/status.h"
#include "firmware/config/robot.h"
#include "firmware/core/kinematics/arm_model.h"

namespace tactus::sim {

using kinematics::JointVector;

struct ArmSimConfig {
  // The default robot's arm and MXT cycle (firmware/config/robot.h).
  kinematics::ArmModel model = config::Robot().arm;
  double cycle_s = config::Robot().arm_cycle_s;
  // The robot's latency (config::Robot::arm_latency_s) as this model makes it up: cycles
  // between an accepted target and its effect, then the servo's lag (a test holds the sum
  // to the robot's).
  int delay_cycles = 2;
  double servo_time_constant_s = 0.004;
  // rad/s and rad/s^2 per joint: the robot's joint speeds (config::Robot::max_joint_speed).
  JointVector max_velocity = config::Robot().max_joint_speed;
  JointVector max_acceleration = JointVector::Constant(30.0);
  double encoder_noise_rad = 0.0;  // sigma per joint reading
  std::uint64_t seed = 2;

  static constexpr int kMaxDelayCycles = 16;
  Status Validate() const;
};

class ArmSim {
 public:
  ArmSim(const ArmSimConfig& config, const JointVector& initial);

  // One MXT target. kOk (accepted), kJointLimit, kNotFinite or kInvalidArgument (a jump
  // beyond the joints' speed over one cycle); refused targets leave the arm holding.
  Status Command(const JointVector& target);
  // One MXT POSE target (the flange in the base frame): the controller's inverse kinematics,
  // nearest the last accepted joints; kUnreachable or kJointLimit refused (the arm holds), as
  // Command otherwise.
  Status CommandPose(const Iso3& flange);
  Iso3 FlangePose() const;  // the pose feedback
  // Advances the servo by dt seconds.
  void Step(double dt);

  JointVector Feedback();  // what the encoders report
  const JointVector& position() const { return q_; }
  const JointVector& velocity() const { return qd_; }
  const ArmSimConfig& config() const { return config_; }
  std::uint32_t refused() const { return refused_; }

 private:
  ArmSimConfig config_;
  Random random_;
  JointVector q_, qd_;
  JointVector accepted_;  // the last accepted target
  std::array<JointVector, ArmSimConfig::kMaxDelayCycles + 1> pipeline_;
  int head_ = 0;
  JointVector setpoint_;
  std::uint32_t refused_ = 0;
};

}  // namespace tactus::sim
