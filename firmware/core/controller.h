// The control core's seam: Controller::Step(inputs) -> outputs, a pure function of its
// state and inputs with all memory inside the object (docs/architecture.md).
//
// One Step per F/T sample (1 kHz by default):
//   raw wrench -> conditioning (bias, tool gravity at the measured orientation, low-pass)
//   -> contact detector -> supervisor (force limit, NaN, watchdogs)
// and, on the steps where the arm wants its next command (each MXT cycle):
//   contact solver (fusion, told the sliding direction) -> world transform (forward
//   kinematics of the measured joints) -> explorer -> trajectory generator (the tip centre
//   and the tool's tilt, synchronised: motion/pose_generator.h) -> supervisor motion checks
//   (the whole tool) -> inverse kinematics of the full pose nearest the last command -> joint
//   command.
// A latched supervisor trip brakes the generator to a stop and holds (category 2); a force
// trip first retracts along the contact force, and a trapped stop that holds the tool pressed
// eases off along it (stop_motion.h). Only Command::kReset clears it.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/contact/contact_detector.h"
#include "firmware/core/contact/contact_estimate.h"
#include "firmware/core/contact/friction_learner.h"
#include "firmware/core/contact/solver_config.h"
#include "firmware/core/contact/wrench_conditioner.h"
#include "firmware/core/controller_config.h"
#include "firmware/core/explore/explorer.h"
#include "firmware/core/explore/host_mission.h"
#include "firmware/core/kinematics/arm_model.h"
#include "firmware/core/motion/pose_generator.h"
#include "firmware/core/safety/force_guard.h"
#include "firmware/core/safety/supervisor.h"
#include "firmware/core/stop_motion.h"
#include "firmware/core/teleop/teleop_skill.h"

namespace tactus {

// kStart begins the exploration; kStartTeleop the operator's mission (the tip goes to
// ControllerInputs::teleop_target through the same guard, supervisor and stop);
// kStartSkills the host's mission (explore/host_mission.h: the skills in
// ControllerInputs::skill, one at a time).
enum class Command : std::uint8_t { kNone, kStart, kStop, kReset, kStartTeleop, kStartSkills };

struct ControllerInputs {
  std::uint64_t now_ns = 0;
  bool ft_new = false;  // an F/T sample arrived this step
  Wrench ft_raw;        // sensor frame, as read
  std::uint16_t ft_device_status = 0;
  bool joints_new = false;  // arm feedback arrived this step
  JointVector joints = JointVector::Zero();
  bool arm_cycle = false;  // the arm waits for its next command
  // The arm's answer to the previous command: kOk, kOffline (its link is lost: the MXT
  // driver after hold_after_missed missed replies; latches an arm timeout) or a refusal
  // (any other status; latches arm_refused). A single missed reply is not a status: it is
  // joints_new = false.
  Status arm_status = Status::kOk;
  bool link_alive = false;  // a host-link message arrived this step
  Command command = Command::kNone;
  // Teleoperation: the operator's tip target (world, tip centre), teleop_new when a fresh one
  // came this step (a stylus sample); without one for TeleopConfig::stale_s the tip holds.
  bool teleop_new = false;
  Vec3 teleop_target = Vec3::Zero();
  // The tool's tilt with it: a rotation vector off the home orientation (pointing down),
  // world frame, rad, bounded to max_tilt_rad (ExplorerOutputs::tilt).
  Vec3 teleop_tilt = Vec3::Zero();
  // The host's mission: a skill sent this step (skill_new; a resend of the last is harmless).
  bool skill_new = false;
  explore::SkillCommand skill;
};

struct ControllerOutputs {
  bool arm_command_valid = false;
  JointVector arm_command = JointVector::Zero();

  explore::State state = explore::State::kIdle;
  explore::Reason reason = explore::Reason::kNone;
  bool transitioned = false;
  safety::Trip trip = safety::Trip::kNone;

  bool contact_recorded = false;
  explore::ContactPoint contact;
  contact::ContactEstimate estimate;  // the solver's result behind it (sensor frame)

  Vec3 tip = Vec3::Zero();  // measured tip centre, world
  Iso3 world_from_sensor = Iso3::Identity();
  Wrench wrench;  // conditioned, sensor frame
  bool in_contact = false;
  bool done = false;
  bool teleop = false;        // the operator's mission is running
  bool teleop_stale = false;  // and its target went stale: the tip holds
  bool host_mission = false;  // the host's mission is running: `skill` says where it is
  explore::SkillReport skill;
  // The answer to this step's skill (kOk taken, kBusy one runs, kInvalidArgument refused).
  Status skill_offer = Status::kOk;
};

class Controller {
 public:
  Status Configure(const ControllerConfig& config);
  const ControllerConfig& config() const { return config_; }

  // Joints that put the tip centre at `tip` in the tool orientation, nearest to `near`.
  Result<JointVector> JointsForTip(const Vec3& tip, const JointVector& near) const;
  // The same with the tool tilted by `tilt` (a rotation vector, world) from it.
  Result<JointVector> JointsForPose(const Vec3& tip, const Vec3& tilt,
                                    const JointVector& near) const;
  // The sensor frame's orientation at `tilt`: Exp(tilt) * tool_orientation.
  Mat3 ToolOrientation(const Vec3& tilt) const;
  void SettleOnMeasured();
  // The tilt the generator is at (the last command's), rad.
  const Vec3& commanded_tilt() const { return motion_.tilt.position; }

  ControllerOutputs Step(const ControllerInputs& in);
  // F/T samples the conditioner held back as one-sample outliers.
  std::uint32_t ft_outliers() const { return conditioner_.outliers(); }
  // The largest one-sample change of the force reading the conditioner took, N.
  double largest_ft_step_n() const { return conditioner_.largest_force_step_n(); }
  // Arm cycles whose motion the force guard slowed (a limited target, a lower cap or a brake).
  std::uint32_t guard_limited_cycles() const { return guard_limited_; }
  const safety::ForceGuard& guard() const { return guard_; }

  // The supervisor's force limit, changed at run time (a host-link command): above zero and
  // at most the compiled maximum (safety::kMaxForceLimitN), else kInvalidArgument and the
  // limit is unchanged. A link can lower the limit, or raise it back up to that maximum.
  Status SetForceLimit(double newtons);

  const explore::Explorer& explorer() const { return explorer_; }
  const teleop::TeleopSkill& teleop() const { return teleop_; }
  const explore::HostMission& host_mission() const { return host_; }
  const safety::Supervisor& supervisor() const { return supervisor_; }
  bool running() const { return running_; }

 private:
  void ArmCycle(ControllerOutputs& out);
  // The explorer's motion through the force guard into the generator's next step.
  void GuardedStep(const explore::ExplorerOutputs& command, const Vec3& force, double dt,
                   motion::PoseStep& step);
  // A mission's cycle (the plane sweep's or the host's): its trips latched, its events and
  // contacts out, its motion guarded and checked; false when the check refused the step (the
  // generator brakes: the mission is to stop).
  bool MissionStep(const explore::ExplorerOutputs& eo, bool trapped, bool unlisted,
                   const Vec3& force, double dt, ControllerOutputs& out, motion::PoseStep& step);
  explore::State MissionState() const { return host_mission_ ? host_.state() : explorer_.state(); }
  // A skill's tilt, scaled down to max_tilt_rad.
  Vec3 BoundedTilt(const Vec3& tilt) const;
  safety::SupervisorInputs SupervisorView(std::uint64_t now) const;
  // The supervisor's check of a motion step: the tip and the whole tool.
  safety::MotionCheck ToolMotion(const motion::PoseState& next) const;

  ControllerConfig config_;
  contact::WrenchConditioner conditioner_{contact::ConditionerConfig{}};
  contact::ContactDetector detector_{contact::ContactDetectorConfig{}};
  contact::FrictionLearner friction_;
  explore::Explorer explorer_;
  teleop::TeleopSkill teleop_;
  bool teleop_mission_ = false;
  explore::HostMission host_;
  bool host_mission_ = false;
  safety::Supervisor supervisor_;
  safety::ForceGuard guard_;
  std::uint32_t guard_limited_ = 0;
  motion::PoseGenerator generator_;
  motion::PoseState motion_;

  bool configured_ = false;
  bool arm_lost_ = false;  // the arm's link reported lost; cleared by its next joints
  bool running_ = false;
  bool have_joints_ = false;
  bool sensor_fault_ = false;
  Wrench last_raw_;
  std::uint32_t repeated_samples_ = 0;
  bool inputs_finite_ = true;
  JointVector measured_ = JointVector::Zero();
  JointVector commanded_ = JointVector::Zero();
  Iso3 world_from_sensor_ = Iso3::Identity();
  Vec3 tip_ = Vec3::Zero();
  Wrench wrench_;
  Vec3 fast_force_ = Vec3::Zero();  // the last sample's unfiltered contact force, sensor frame
  bool in_contact_ = false;
  std::uint64_t last_ft_ns_ = 0;
  // Since the last arm cycle, for the explorer: the largest one-sample step of the force
  // taken, along the last contact normal or across the slide, and the longest time between
  // the samples taken.
  double ft_step_n_ = 0.0;
  std::uint64_t ft_step_gap_ns_ = 0;
  std::uint64_t last_taken_ft_ns_ = 0;
  bool taken_ft_ = false;
  std::uint64_t last_arm_ns_ = 0;
  std::uint64_t now_ns_ = 0;  // this step's
  std::uint64_t last_link_ns_ = 0;
  StopMotion stop_motion_;             // after a latched trip
  Vec3 last_normal_ = Vec3::UnitX();   // the tip's, sensor frame, from the last good estimate
  Vec3 last_binormal_ = Vec3::Zero();  // across the slide (sensor frame); zero when not sliding
  double cross_slide_allowance_n_ = 0.0;
};

}  // namespace tactus
