#include "firmware/core/controller.h"

#include <algorithm>

#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/kinematics/forward.h"

namespace tactus {
namespace {
constexpr double kEnvelopeMargin = 0.002;  // m between the object's envelope and the tip's paths
// Friction can swing across the slide by up to its size at stick and slip (the property runs'
// rough bottles: 0.69 N at a 0.43 ratio): a step of the reading across the slide counts only
// above that ratio times the force setpoint.
constexpr double kCrossSlideFrictionRatio = 0.5;
// rad/s: the turn rate the explorer is told when the guard allows none while pressed.
constexpr double kLeastTurnRate = 1e-6;
}  // namespace

Status Controller::Configure(const ControllerConfig& config) {
  const Status s = config.Validate();
  if (s != Status::kOk) return s;
  config_ = config;
  config_.explorer.tip_radius = config.solver.tool.tip_radius;
  // The explorer's floor is the guard's: one table.
  config_.explorer.floor_z = config.guard.floor_z;
  // A leaned follow's lean stops turning near the wrist's limits (explore/lean.h).
  const kinematics::Joint& j4 = config.arm.joints[3];
  const kinematics::Joint& j6 = config.arm.joints[5];
  config_.explorer.wrist_limits << j4.lower, j4.upper, j6.lower, j6.upper;
  // y += alpha (x - y) each sample is a first-order lag of time constant -T / ln(1 - alpha).
  const double alpha = config.conditioner.lowpass_alpha;
  config_.explorer.force_filter_time_constant_s =
      alpha < 1.0 ? -config.sensor_period_s / std::log(1.0 - alpha) : 0.0;
  // The guard's latency and brake follow from the rest of the configuration.
  config_.guard.latency_s = config.sensor_period_s + config.arm_cycle_s + config.arm_latency_s;
  config_.guard.deceleration = config.cartesian.acceleration;
  config_.guard.jerk = config.cartesian.jerk;
  config_.guard.turn_deceleration = config.angular.acceleration;
  config_.guard.turn_jerk = config.angular.jerk;
  config_.guard.shaft_length = config.solver.tool.tip_centre.norm();
  // The object stands within the explorer's search radius and below its safe height: the
  // tip's descent at the search radius and its moves over the top are outside it.
  config_.guard.tip_radius = config.solver.tool.tip_radius;
  config_.guard.envelope_centre = config.explorer.centre_guess;
  config_.guard.envelope_radius = std::fmax(
      0.0, config.explorer.search_radius - config.solver.tool.tip_radius - kEnvelopeMargin);
  config_.guard.envelope_top =
      config.explorer.safe_z - config.solver.tool.tip_radius - kEnvelopeMargin;
  static_cast<void>(guard_.Configure(config_.guard));
  conditioner_ = contact::WrenchConditioner(config.conditioner);
  detector_ = contact::ContactDetector(config.detector);
  friction_ = contact::FrictionLearner(config.friction);
  static_cast<void>(explorer_.Configure(config_.explorer));
  explore::HostMissionLimits host_limits;
  host_limits.lower = config_.limits.workspace_lower;
  host_limits.upper = config_.limits.workspace_upper;
  host_limits.max_tilt_rad = config_.max_tilt_rad;
  if (host_.Configure(config_.explorer, host_limits) != Status::kOk)
    return Status::kInvalidArgument;
  if (teleop_.Configure(config_.teleop, config_.limits.workspace_lower,
                        config_.limits.workspace_upper) != Status::kOk)
    return Status::kInvalidArgument;
  static_cast<void>(supervisor_.SetLimits(config.limits));
  // The whole tool against the workspace and the table (the tool geometry is validated).
  static_cast<void>(
      supervisor_.SetTool({config.solver.tool.tip_radius, config.solver.tool.shaft_radius}));
  guard_limited_ = 0;
  cross_slide_allowance_n_ = kCrossSlideFrictionRatio * config.explorer.force_setpoint_n;
  static_cast<void>(generator_.SetLimits(config.cartesian, config.angular));
  configured_ = true;
  running_ = false;
  arm_lost_ = false;
  return Status::kOk;
}

safety::SupervisorInputs Controller::SupervisorView(std::uint64_t now) const {
  safety::SupervisorInputs s;
  s.now_ns = now;
  s.inputs_finite = inputs_finite_;
  s.force_n = wrench_.force.norm();
  s.sensor_fault = sensor_fault_;
  s.last_ft_ns = last_ft_ns_;
  s.last_arm_ns = last_arm_ns_;
  s.last_link_ns = last_link_ns_;
  return s;
}

Status Controller::SetForceLimit(double newtons) {
  safety::SupervisorLimits limits = supervisor_.limits();
  limits.force_limit_n = newtons;
  const Status s = supervisor_.SetLimits(limits);
  if (s == Status::kOk) config_.limits = limits;
  return s;
}

ControllerOutputs Controller::Step(const ControllerInputs& in) {
  ControllerOutputs out;
  if (!configured_) return out;
  now_ns_ = in.now_ns;
  if (in.joints_new) {
    if (in.joints.allFinite()) {
      measured_ = in.joints;
      world_from_sensor_ =
          kinematics::Flange(config_.arm, measured_) * config_.solver.tool.flange_from_sensor;
      tip_ = world_from_sensor_ * config_.solver.tool.tip_centre;
      last_arm_ns_ = in.now_ns;
      have_joints_ = true;
      // The arm's link back after it was lost (the driver's handshake made again): the
      // command starts again from where the arm is, not from where the brake went meanwhile.
      if (arm_lost_) SettleOnMeasured();
      arm_lost_ = false;
    } else {
      inputs_finite_ = false;
    }
  }
  if (in.ft_new) {
    if (!AllFinite(in.ft_raw)) {
      inputs_finite_ = false;
    } else {
      const Vec3 g = world_from_sensor_.linear().transpose() * config_.gravity_world;
      const contact::ConditionedWrench c = conditioner_.Update(in.ft_raw, g);
      last_ft_ns_ = in.now_ns;
      if (!c.held && c.status != Status::kNotFinite) {
        // Along the contact's normal: friction's part can change faster than the tip moves
        // (a stuck contact's tangential stiffness), the normal force cannot.
        // Across the slide, less what friction's swing at stick and slip can make there.
        const double across = std::abs(c.force_step.dot(last_binormal_)) - cross_slide_allowance_n_;
        ft_step_n_ =
            std::fmax(ft_step_n_, std::fmax(std::abs(c.force_step.dot(last_normal_)), across));
        if (taken_ft_) ft_step_gap_ns_ = std::max(ft_step_gap_ns_, in.now_ns - last_taken_ft_ns_);
        last_taken_ft_ns_ = in.now_ns;
        taken_ft_ = true;
      }
      const bool repeated =
          in.ft_raw.force == last_raw_.force && in.ft_raw.torque == last_raw_.torque;
      repeated_samples_ = repeated ? repeated_samples_ + 1 : 0;
      last_raw_ = in.ft_raw;
      const bool stuck = config_.stuck_samples > 0 && repeated_samples_ >= config_.stuck_samples;
      sensor_fault_ = c.status == Status::kSaturated || in.ft_device_status != 0 || stuck;
      if (c.status == Status::kOk) {
        wrench_ = c.wrench;
        fast_force_ = c.unfiltered_force;
        in_contact_ = detector_.Update(wrench_.force.norm());
      } else if (c.status == Status::kBusy) {
        detector_.Reset();
        in_contact_ = false;
        fast_force_ = Vec3::Zero();
      }
    }
  }
  if (in.link_alive) last_link_ns_ = in.now_ns;
  if (in.teleop_new && running_ && teleop_mission_)
    teleop_.Offer(in.teleop_target, in.now_ns, in.teleop_tilt);
  // The arm's link reported lost (the MXT driver after its missed replies): an arm timeout;
  // anything else not ok is a refusal.
  if (in.arm_status == Status::kOffline) arm_lost_ = true;
  if (running_ && in.arm_status != Status::kOk) {
    supervisor_.Latch(in.arm_status == Status::kOffline ? safety::Trip::kArmTimeout
                                                        : safety::Trip::kArmRefused);
  }

  switch (in.command) {
    case Command::kStart:
    case Command::kStartTeleop:
    case Command::kStartSkills:
      if (have_joints_ && !running_ && !supervisor_.tripped()) {
        // The tool turns from where it is to what the skills ask.
        SettleOnMeasured();
        teleop_mission_ = in.command == Command::kStartTeleop;
        host_mission_ = in.command == Command::kStartSkills;
        if (host_mission_) {
          host_.Start(motion_.tilt.position);
        } else if (teleop_mission_) {
          // The operator's mission re-zeroes once, the tip held still and free, before it
          // moves (the explorer re-zeroes before each plane).
          teleop_.Start(tip_, in.now_ns, motion_.tilt.position);
          static_cast<void>(conditioner_.StartRezero(config_.rezero_samples));
          detector_.Reset();
          in_contact_ = false;
        } else {
          explorer_.Start(tip_);
        }
        last_ft_ns_ = last_arm_ns_ = last_link_ns_ = in.now_ns;
        stop_motion_.Clear();
        ft_step_n_ = 0.0;
        ft_step_gap_ns_ = 0;
        running_ = true;
      }
      break;
    case Command::kStop:
      supervisor_.Latch(safety::Trip::kCommanded);
      break;
    case Command::kReset:
      if (supervisor_.Reset(SupervisorView(in.now_ns)) == Status::kOk) {
        stop_motion_.Clear();
        if (teleop_mission_ || MissionState() == explore::State::kIdle) running_ = false;
      }
      break;
    case Command::kNone:
      break;
  }
  // (Not after a trip: the mission has stopped, and a refusal would hide the trip's cause.)
  if (in.skill_new && running_ && host_mission_ && !supervisor_.tripped())
    out.skill_offer = host_.Offer(in.skill);
  if (running_) static_cast<void>(supervisor_.Check(SupervisorView(in.now_ns)));
  if (running_ && in.arm_cycle) ArmCycle(out);

  out.trip = supervisor_.trip();
  out.state = MissionState();
  out.tip = tip_;
  out.world_from_sensor = world_from_sensor_;
  out.wrench = wrench_;
  out.in_contact = in_contact_;
  out.done = !host_mission_ && explorer_.done();
  out.host_mission = running_ && host_mission_;
  if (host_mission_) out.skill = host_.Report();
  out.teleop = running_ && teleop_mission_;
  out.teleop_stale = out.teleop && teleop_.stale();
  return out;
}

void Controller::ArmCycle(ControllerOutputs& out) {
  const double dt = config_.arm_cycle_s;
  const Mat3 rotation = world_from_sensor_.linear();
  explore::ExplorerInputs ei;
  ei.dt = dt;
  ei.now_ns = now_ns_;
  ei.tip = tip_;
  ei.commanded = motion_.tip.position;
  ei.commanded_velocity = motion_.tip.velocity;
  ei.commanded_tilt = motion_.tilt.position;
  ei.commanded_tilt_velocity = motion_.tilt.velocity;
  ei.wrist = {commanded_(3), commanded_(5)};
  ei.in_contact = in_contact_;
  // How fast the guard lets the tool turn while it presses at the setpoint on the stiffness it
  // plans with: a leaned follow's lean turns with the tip no faster (explore/lean.h). None at
  // all (a setpoint at the guard's stop force) is the least rate, not 0, which means no limit.
  // Only a leaned follow reads it: an explorer that never leans is told none.
  if (config_.explorer.undercut_lean > 0.0) {
    ei.turn_rate = std::fmax(
        kLeastTurnRate,
        guard_.TurnRateCap(Vec3(0.0, 0.0, config_.explorer.force_setpoint_n),
                           guard_.PlanningStiffness(explorer_.stiffness_measured()), 0.0));
  }
  ei.rezeroing = conditioner_.rezeroing();
  ei.force = rotation * wrench_.force;
  ei.force_step_n = ft_step_n_;
  ei.force_step_s = std::fmax(static_cast<double>(ft_step_gap_ns_) * 1e-9, config_.sensor_period_s);
  ft_step_n_ = 0.0;
  ft_step_gap_ns_ = 0;
  if (conditioner_.rezeroing()) {
    friction_.Rezeroed();
  } else {
    friction_.Advance(dt);
  }
  if (in_contact_ && (host_mission_ ? host_.WantsContact() : explorer_.WantsContact())) {
    contact::FusionOptions options;
    // Told the sliding direction only while the tip clearly slides: the commanded velocity's
    // part along the surface (at the last normal) above min_sliding_speed. Pressing or
    // regulating the force moves the tip along the normal, and a stuck contact's friction
    // has no known direction.
    Vec3 velocity = rotation.transpose() * motion_.tip.velocity;
    velocity -= velocity.dot(last_normal_) * last_normal_;
    const bool sliding = velocity.norm() > config_.min_sliding_speed;
    const bool learning = friction_.learning();
    if (sliding) {
      options.friction = learning ? contact::FrictionModel::kSlidingDirection
                                  : contact::FrictionModel::kSlidingKnownRatio;
      options.tip_velocity = velocity;
      options.friction_ratio = friction_.ratio();
    }
    contact::SolverConfig solver = config_.solver;
    solver.noise = solver.noise.WithDrift(config_.drift_10min, friction_.since_rezero_s());
    out.estimate = contact::SolveFusion(solver, wrench_, options);
    if (sliding && learning) friction_.Offer(out.estimate);
    ei.contact_status = out.estimate.status;
    ei.contact_point = world_from_sensor_ * out.estimate.point;
    ei.tip_normal = rotation * out.estimate.normal;
    ei.normal_force = out.estimate.normal_force;
    ei.point_sigma = out.estimate.point_sigma;
    if (out.estimate.ok()) last_normal_ = out.estimate.normal;
    // Across the slide: neither the normal force nor friction (which opposes the slide) acts
    // there, so a step of the reading along it is the sensor's, not the contact's (a bias
    // jump on the tool axis while following a side; the fault matrix's bias jump).
    const Vec3 across = last_normal_.cross(velocity);
    last_binormal_ =
        sliding && across.norm() > 1e-9 ? Vec3(across.normalized()) : Vec3(Vec3::Zero());
  } else {
    last_binormal_ = Vec3::Zero();
  }

  motion::PoseStep step;
  if (supervisor_.tripped()) {
    if (explorer_.state() != explore::State::kIdle) explorer_.Stop();
    if (host_.state() != explore::State::kIdle) host_.Stop();
    explore::ExplorerOutputs after;
    if (stop_motion_.Update(supervisor_.trip(), motion_, ei.force, config_.force_retract_m,
                            after)) {
      GuardedStep(after, rotation * fast_force_, dt, step);
    } else {
      generator_.Brake(motion_, dt, step);
    }
  } else if (teleop_mission_) {
    // The operator's target, through the same guard and motion checks as the explorer's.
    GuardedStep(teleop_.Update(now_ns_, conditioner_.rezeroing(), motion_.tip.position,
                               motion_.tilt.position),
                rotation * fast_force_, dt, step);
    if (supervisor_.CheckMotion(ToolMotion(step.next)) != safety::Trip::kNone)
      generator_.Brake(motion_, dt, step);
  } else if (host_mission_) {
    const explore::ExplorerOutputs eo = host_.Update(ei);  // (before its trips are read)
    if (!MissionStep(eo, host_.trapped(), host_.unlisted() > 0, rotation * fast_force_, dt, out,
                     step))
      host_.Stop();
  } else {
    const explore::ExplorerOutputs eo = explorer_.Update(ei);
    if (!MissionStep(eo, explorer_.trapped(), explorer_.unlisted() > 0, rotation * fast_force_, dt,
                     out, step))
      explorer_.Stop();
  }
  const Result<JointVector> q =
      JointsForPose(step.next.tip.position, step.next.tilt.position, commanded_);
  // A pose the arm cannot reach from the last command within a cycle at its joint speeds (the
  // nearest solution took another branch): not sent.
  const bool too_fast = q.ok() && ((q.value() - commanded_).cwiseAbs().array() >
                                   config_.max_joint_speed.array() * config_.arm_cycle_s)
                                      .any();
  if (q.ok() && !too_fast) {
    commanded_ = q.value();
    motion_ = step.next;
  } else {
    supervisor_.Latch(safety::Trip::kUnreachable);
  }
  out.arm_command_valid = true;
  out.arm_command = commanded_;
}

}  // namespace tactus
