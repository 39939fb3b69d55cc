#include "firmware/core/explore/host_mission.h"

#include <cmath>

#include "firmware/core/explore/skill_configs.h"
#include "firmware/core/explore/transitions.h"

namespace tactus::explore {
namespace {

// A touch direction shorter than this is no direction.
constexpr double kLeastDirection = 1e-6;

bool Finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

const char* SkillOutcomeName(SkillOutcome o) {
  switch (o) {
    case SkillOutcome::kNone:
      return "none";
    case SkillOutcome::kArrived:
      return "arrived";
    case SkillOutcome::kHit:
      return "hit";
    case SkillOutcome::kTouched:
      return "touched";
    case SkillOutcome::kMissed:
      return "missed";
    case SkillOutcome::kLost:
      return "lost";
    case SkillOutcome::kShaftContact:
      return "shaft_contact";
    case SkillOutcome::kNotFree:
      return "not_free";
    case SkillOutcome::kTrapped:
      return "trapped";
  }
  return "unknown";
}

Status HostMissionLimits::Validate() const {
  if (!Finite(lower) || !Finite(upper) || !std::isfinite(max_travel) ||
      !std::isfinite(max_tilt_rad))
    return Status::kNotFinite;
  if (!((upper - lower).minCoeff() > 2.0 * HostMission::kWorkspaceMargin) || !(max_travel > 0.0) ||
      !(max_tilt_rad >= 0.0))
    return Status::kInvalidArgument;
  return Status::kOk;
}

Status HostMission::Configure(const ExplorerConfig& config, const HostMissionLimits& limits) {
  Status s = config.Validate();
  if (s == Status::kOk) s = limits.Validate();
  if (s == Status::kOk) s = transit_.Configure(TransitConfigOf(config));
  if (s == Status::kOk) s = press_.Configure(PressConfigOf(config));
  if (s == Status::kOk) s = back_off_.Configure(BackOffConfigOf(config));
  if (s != Status::kOk) return s;
  config_ = config;
  limits_ = limits;
  recorder_.SetDelay(0);
  state_ = State::kIdle;
  return Status::kOk;
}

void HostMission::Start(const Vec3& tilt) {
  pool_.Reset(config_.default_stiffness);
  recorder_.Clear();
  tilt_ = tilt;
  pending_ = any_taken_ = trapped_ = shaft_met_ = false;
  taken_ = ended_ = 0;
  outcome_ = SkillOutcome::kNone;
  refused_ = touches_ = unlisted_ = 0;
  ExplorerOutputs ignored;
  Fire(Event::kStart, State::kAwait, ignored);
}

void HostMission::Stop() {
  ExplorerOutputs ignored;
  pending_ = false;
  Fire(Event::kStop, State::kIdle, ignored);
}

bool HostMission::Valid(const SkillCommand& skill) const {
  switch (skill.kind) {
    case SkillKind::kMove: {
      if (!Finite(skill.target) || !Finite(skill.tilt)) return false;
      const Vec3 margin = Vec3::Constant(kWorkspaceMargin);
      return (skill.target.array() >= (limits_.lower + margin).array()).all() &&
             (skill.target.array() <= (limits_.upper - margin).array()).all() &&
             skill.tilt.norm() <= limits_.max_tilt_rad;
    }
    case SkillKind::kTouch:
      return Finite(skill.direction) && skill.direction.norm() > kLeastDirection &&
             std::isfinite(skill.travel) && skill.travel > 0.0 &&
             skill.travel <= limits_.max_travel;
  }
  return false;
}

Status HostMission::Offer(const SkillCommand& skill) {
  if (any_taken_ && skill.sequence == taken_) return Status::kOk;  // sent again
  if (state_ == State::kIdle || state_ == State::kDone || !Valid(skill) ||
      (any_taken_ && skill.sequence != static_cast<std::uint16_t>(taken_ + 1))) {
    ++refused_;
    return Status::kInvalidArgument;
  }
  if (state_ != State::kAwait || pending_) return Status::kBusy;
  skill_ = skill;
  taken_ = skill.sequence;
  any_taken_ = true;
  pending_ = true;
  return Status::kOk;
}

void HostMission::Fire(Event event, State to, ExplorerOutputs& out) {
  // Not a transition the table knows: a defect. Stop and hold as a trapped tool does.
  if (!FireTransition(state_, event, to, out.transitioned, out.reason)) {
    ++unlisted_;
    trapped_ = true;
  }
}

void HostMission::End(SkillOutcome outcome, Event event, State to, ExplorerOutputs& out) {
  outcome_ = outcome;
  ended_ = taken_;
  Fire(event, to, out);
}

void HostMission::Begin(const ExplorerInputs& in, ExplorerOutputs& out) {
  pending_ = false;
  if (skill_.kind == SkillKind::kMove) {
    transit_.Clear();
    transit_.Add(skill_.target, false, skill_.tilt);
    transit_.ResetHits();
    transit_.Begin(false);
    tilt_ = skill_.tilt;
    Fire(Event::kCommanded, State::kTransit, out);
    out.mode = MotionMode::kHold;
    return;
  }
  out.mode = MotionMode::kHold;
  // The re-zero wants the tool still: after a missed touch it is still braking.
  if (!AtRest(in)) {
    pending_ = true;
    return;
  }
  if (in.in_contact) {  // the re-zero would take the contact for the bias
    outcome_ = SkillOutcome::kNotFree;
    ended_ = taken_;
    return;
  }
  rezero_.Begin();
  out.request_rezero = true;
  Fire(Event::kCommanded, State::kRezero, out);
}

ExplorerOutputs HostMission::Update(const ExplorerInputs& in) {
  ExplorerOutputs out;
  recorder_.Stamp(in.now_ns, in.point_sigma);
  switch (state_) {
    case State::kAwait:
      out.mode = MotionMode::kHold;
      if (pending_) Begin(in, out);
      break;
    case State::kTransit:
      UpdateTransit(in, out);
      break;
    case State::kRezero:
      out.mode = MotionMode::kVelocity;
      if (rezero_.Update(in.rezeroing) == Rezero::Progress::kDone) {
        guarded_.Begin(skill_.direction, skill_.travel, in.tip, config_.guarded_speed,
                       config_.floor_z);
        Fire(Event::kRezeroed, State::kGuardedMove, out);
      }
      break;
    case State::kGuardedMove:
      UpdateGuarded(in, out);
      break;
    case State::kPress:
      UpdatePress(in, out);
      break;
    case State::kDwell:
      UpdateDwell(in, out);
      break;
    case State::kBackOff:
      UpdateBackOff(in, out);
      break;
    default:
      out.mode = MotionMode::kHold;
      break;
  }
  out.tilt = tilt_;
  ContactPoint released;
  if (!out.record && recorder_.Release(released)) {
    out.record = true;
    out.contact = released;
  }
  out.state = state_;
  return out;
}

void HostMission::UpdateTransit(const ExplorerInputs& in, ExplorerOutputs& out) {
  switch (transit_.Update(in.commanded, in.commanded_tilt, AtRest(in), in.in_contact,
                          in.force.norm())) {
    case Transit::Progress::kBraking:
      out.mode = MotionMode::kHold;
      return;
    case Transit::Progress::kMoving:
      out.mode = MotionMode::kPosition;
      out.target = transit_.Target();
      return;
    case Transit::Progress::kHit:
    case Transit::Progress::kArrivedTouching:
      // (Not against the motion: leaving a touch, the surface pushes along it.)
      BeginBackOff(in, in.force, Vec3::Zero(), -in.commanded_velocity, Event::kUnexpectedContact,
                   SkillOutcome::kHit, out);
      return;
    case Transit::Progress::kArrived:
      out.mode = MotionMode::kPosition;
      out.target = transit_.Target();
      End(SkillOutcome::kArrived, Event::kArrived, State::kAwait, out);
      return;
  }
}

void HostMission::UpdateGuarded(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = guarded_.Velocity();
  switch (guarded_.Update(in.tip, in.in_contact)) {
    case GuardedMove::Progress::kMoving:
      return;
    case GuardedMove::Progress::kContact:
      press_.Begin(guarded_.direction(), in.commanded, guarded_.start(),
                   guarded_.travel() + config_.max_press_travel, false);
      off_tip_.Reset();
      Fire(Event::kContact, State::kPress, out);
      out.target = press_.Velocity();
      return;
    case GuardedMove::Progress::kMaxTravel:
      out.mode = MotionMode::kHold;
      out.target = Vec3::Zero();
      End(SkillOutcome::kMissed, Event::kMaxTravel, State::kAwait, out);
      return;
  }
}

void HostMission::UpdatePress(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = press_.Velocity();
  const Vec3& d = press_.direction();
  if (off_tip_.Update(in.in_contact, in.contact_status)) {
    BeginBackOff(in, in.force, d, -d, Event::kShaftContact, SkillOutcome::kShaftContact, out);
    return;
  }
  switch (press_.Update(in)) {
    case Press::Progress::kPressing:
      return;
    case Press::Progress::kLost:
    case Press::Progress::kOvershot:
    case Press::Progress::kHeld:
    case Press::Progress::kTopFace:  // (not asked for: the press begins without the face rule)
      BeginBackOff(in, in.force, d, -d, Event::kContactLost, SkillOutcome::kLost, out);
      return;
    case Press::Progress::kReached:
      break;
  }
  if (press_.measured_stiffness() > 0.0) pool_.Add(press_.measured_stiffness());
  dwell_.Begin(config_.top_dwell_cycles);
  Fire(Event::kForceReached, State::kDwell, out);
  out.mode = MotionMode::kHold;
  out.target = Vec3::Zero();
}

void HostMission::UpdateDwell(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kHold;
  out.target = Vec3::Zero();
  const Vec3& d = press_.direction();
  if (off_tip_.Update(in.in_contact, in.contact_status)) {
    BeginBackOff(in, in.force, d, -d, Event::kShaftContact, SkillOutcome::kShaftContact, out);
    return;
  }
  switch (dwell_.Update(in)) {
    case Dwell::Progress::kHolding:
      return;
    case Dwell::Progress::kTouchLost:  // pressed on, back to the setpoint
      out.mode = MotionMode::kVelocity;
      out.target = press_.Velocity();
      return;
    case Dwell::Progress::kLost:
      BeginBackOff(in, in.force, d, -d, Event::kContactLost, SkillOutcome::kLost, out);
      return;
    case Dwell::Progress::kDone:
      break;
  }
  if (!dwell_.solved()) {  // held, but never one solution: nothing to record
    BeginBackOff(in, in.force, d, -d, Event::kContactLost, SkillOutcome::kLost, out);
    return;
  }
  const ContactPoint c =
      recorder_.Make(dwell_.point(), dwell_.normal(), dwell_.force(), pool_.value(), kHostPlane);
  if (recorder_.Hold(c, true, out.contact)) out.record = true;
  ++touches_;
  // Back the way it came: the touch's direction reversed, whatever the force says.
  BeginBackOff(in, Vec3::Zero(), d, -d, Event::kTouched, SkillOutcome::kTouched, out);
}

void HostMission::BeginBackOff(const ExplorerInputs& in, const Vec3& away, const Vec3& pushing,
                               const Vec3& fallback, Event event, SkillOutcome outcome,
                               ExplorerOutputs& out) {
  back_off_.Begin(in.commanded, away, pushing, fallback, in.force.norm(), false);
  if (event == Event::kShaftContact) shaft_met_ = true;
  after_backoff_ = outcome;
  Fire(event, State::kBackOff, out);
  out.mode = MotionMode::kPosition;
  out.target = back_off_.Target();
  out.speed_cap = config_.near_transit_speed;
}

void HostMission::UpdateBackOff(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kPosition;
  out.speed_cap = config_.near_transit_speed;
  switch (back_off_.Update(in.commanded, AtRest(in), in.in_contact, in.force.norm(), in.dt)) {
    case BackOff::Progress::kMoving:
      out.target = back_off_.Target();
      return;
    case BackOff::Progress::kStillTouching:  // along the force it feels now
      back_off_.Begin(in.commanded, in.force, Vec3::Zero(), back_off_.Target() - in.commanded,
                      in.force.norm(), true);
      out.target = back_off_.Target();
      return;
    case BackOff::Progress::kWedged:
      // Into something again: stop and hold, never push harder (the controller latches it
      // and eases a held press off, stop_motion.h).
      out.mode = MotionMode::kHold;
      out.target = Vec3::Zero();
      trapped_ = true;
      End(SkillOutcome::kTrapped, Event::kTrapped, State::kDone, out);
      return;
    case BackOff::Progress::kClear:
      out.target = back_off_.Target();
      End(after_backoff_, Event::kBackedOff, State::kAwait, out);
      return;
  }
}

}  // namespace tactus::explore
