// The skill runner's transits, re-zeros, searches and ways out (explorer.h); its contact
// states (press, dwell, follow) are explorer_contact.cc.
#include "firmware/core/explore/explorer.h"

#include "firmware/core/explore/skill_configs.h"
#include "firmware/core/explore/transitions.h"

namespace tactus::explore {

Status Explorer::Configure(const ExplorerConfig& config) {
  const Status s = config.Validate();
  if (s != Status::kOk) return s;
  // Each skill its share; the first refusal is returned.
  Status skill = recovery_.Configure(config);
  if (skill == Status::kOk) skill = transit_.Configure(TransitConfigOf(config));
  if (skill == Status::kOk) skill = press_.Configure(PressConfigOf(config));
  if (skill == Status::kOk) skill = follow_.Configure(FollowConfigOf(config));
  if (skill == Status::kOk) skill = mission_.Configure(config);
  if (skill != Status::kOk) return skill;
  config_ = config;
  pool_.Reset(config.default_stiffness);
  rise_pool_.Reset(config.default_stiffness);
  state_ = State::kIdle;
  recorder_.SetDelay(config.pending_points);
  undercut_.Configure(config.undercut_cycles, config.undercut_normal_z);
  return Status::kOk;
}

void Explorer::Fire(Event event, State to, ExplorerOutputs& out) {
  // Not a transition the table knows: a defect. Stop and hold as a trapped tool does.
  if (!FireTransition(state_, event, to, out.transitioned, out.reason)) {
    ++unlisted_;
    trapped_ = true;
  }
}

void Explorer::Start(const Vec3& tip) {
  reading_jumps_ = 0;
  shaft_met_ = false;
  follow_.ResetRun();
  transit_.ResetHits();
  recovery_.Reset();
  pool_.Reset(config_.default_stiffness);
  rise_pool_.Reset(config_.default_stiffness);
  recorder_.Clear();
  undercut_.Reset();
  trapped_ = false;
  unlisted_ = 0;
  top_contacts_ = 0;
  ExplorerOutputs ignored;
  commanded_ = tip;
  mission_.Start(tip, *this, ignored);
}

void Explorer::Stop() {
  ExplorerOutputs ignored;
  Fire(Event::kStop, State::kIdle, ignored);
}

void Explorer::PositionTarget(const Vec3& target, bool capped, ExplorerOutputs& out) const {
  out.mode = MotionMode::kPosition;
  out.target = target;
  out.speed_cap = capped ? config_.near_transit_speed : 0.0;
}

void Explorer::BeginTransit(State to, Event event, ExplorerOutputs& out) {
  // Where a re-zero comes next, the tip must arrive free.
  transit_.Begin(to == State::kTransit || to == State::kTopTransit);
  Fire(event, to, out);
}

void Explorer::BeginGuarded(State s, const Vec3& direction, double travel, const Vec3& from,
                            Event event, ExplorerOutputs& out) {
  guarded_.Begin(direction, travel, from, config_.guarded_speed, config_.floor_z);
  Fire(event, s, out);
}

void Explorer::BeginRezero(State s, Event event, ExplorerOutputs& out) {
  out.request_rezero = true;
  rezero_.Begin();
  Fire(event, s, out);
}

ExplorerOutputs Explorer::Update(const ExplorerInputs& in) {
  ExplorerOutputs out;
  commanded_ = in.commanded;
  wrist_ = in.wrist;
  recorder_.Stamp(in.now_ns, in.point_sigma);
  // Where the tip went (an escape retraces it, so not while it does: its points are indexed
  // from the newest).
  if (state_ != State::kIdle && state_ != State::kDone && state_ != State::kEscape)
    recovery_.Remember(Pose(in));
  const State before = state_;
  UpdateState(in, out);
  // The tool turns only on a transit (to its waypoint's tilt, whose state the wrist's then is),
  // on a leaned follow (with the tip) and on an escape (back as it was at each point of the
  // path it retraces); anywhere else it stays turned as it was when the state began: a
  // back-off from a transit cut short does not turn the shaft on into what it met.
  if (InTransit()) {
    mission_.route().Adopt(transit_);
  } else if (state_ == State::kEscape) {  // turned back as it was on the path it retraces
    lean().Adopt(recovery_.escape_target().tilt, recovery_.escape_target().azimuth);
  } else if (state_ != State::kFollow && state_ != before) {
    lean().Hold(in.commanded_tilt);
  }
  out.tilt = lean().tilt();
  if (unlisted_ > 0 && state_ == State::kDone) {  // stopped on a defect: hold from here
    out.mode = MotionMode::kHold;
    out.target = Vec3::Zero();
  }
  // A held contact goes out when this update recorded none.
  ContactPoint released;
  if (!out.record && recorder_.Release(released)) {
    out.record = true;
    out.contact = released;
  }
  out.state = state_;
  return out;
}

void Explorer::UpdateState(const ExplorerInputs& in, ExplorerOutputs& out) {
  if (mission_.phase() == Phase::kSides &&
      (state_ == State::kGuardedMove || state_ == State::kReacquire || state_ == State::kSearch ||
       state_ == State::kPress || state_ == State::kFollow)) {
    // A plane that goes on for longer than this is not closing (a follow round a sphere's
    // underside whose normal never turned went on for 340 s in the property runs).
    if (mission_.sweep().Tick(in.dt)) {
      mission_.GiveUp(Event::kPlaneGivenUp, *this, out);
      return;
    }
  }
  switch (state_) {
    case State::kIdle:
    case State::kAwait:  // (the host's mission's, explore/host_mission.h)
    case State::kDone:
      out.mode = MotionMode::kHold;
      break;
    case State::kTransit:
    case State::kTopTransit:
    case State::kRetract:
    case State::kClosePlane:
      UpdateTransit(in, out);
      break;
    case State::kRezero:
    case State::kTopRezero:
      UpdateRezero(in, out);
      break;
    case State::kGuardedMove:
    case State::kTopMove:
    case State::kReacquire:
    case State::kSearch:
      UpdateGuarded(in, out);
      break;
    case State::kPress:
    case State::kTopPress:
      UpdatePress(in, out);
      break;
    case State::kDwell:
      UpdateDwell(in, out);
      break;
    case State::kFollow:
      UpdateFollow(in, out);
      break;
    case State::kEscape:
      UpdateEscape(in, out);
      break;
    case State::kBackOff:
      Apply(recovery_.UpdateBackOff(Pose(in), AtRest(in), in.in_contact, in.force, in.dt,
                                    follow_.last_normal(), mission_.Outward(commanded_),
                                    mission_.Zone()),
            out);
      break;
  }
}

void Explorer::Apply(Recovery::Step step, ExplorerOutputs& out) {
  if (recovery_.escape_begun()) DropPending();
  switch (step) {
    case Recovery::Step::kBackingOff:
      if (recovery_.entered()) Fire(recovery_.event(), State::kBackOff, out);
      PositionTarget(recovery_.target(), recovery_.capped(), out);
      return;
    case Recovery::Step::kEscaping:
      if (recovery_.entered()) Fire(recovery_.event(), State::kEscape, out);
      PositionTarget(recovery_.target(), true, out);
      return;
    case Recovery::Step::kTrapped:
      StopTrapped(out);
      return;
    case Recovery::Step::kClear:
      PositionTarget(recovery_.target(), recovery_.capped(), out);
      mission_.BackedOff(recovery_.from(), recovery_.backoff_cause(), *this, out);
      return;
    case Recovery::Step::kEscaped:
      // Out. The place it got stuck in is left, as after any back-off there.
      PositionTarget(recovery_.target(), true, out);
      mission_.Escaped(*this, out);
      return;
  }
}

void Explorer::TransitHit(const ExplorerInputs& in, ExplorerOutputs& out) {
  PlaneSweep::BackedOffFrom from = PlaneSweep::BackedOffFrom::kPlane;
  const bool from_way = mission_.HitFrom(in.commanded, transit_, state_, in.force, from);
  switch (transit_.Hit()) {
    case Transit::AfterHit::kTrapped:
      StopTrapped(out);
      return;
    case Transit::AfterHit::kEscape:
      BeginEscape(in, out, Event::kUnexpectedContact);
      return;
    case Transit::AfterHit::kBackOff:
      break;
  }
  // (Not against the motion: leaving a touch, the surface pushes along it.)
  BeginBackOff(in.force, Vec3::Zero(), -in.commanded_velocity, in.force.norm(), out,
               Event::kUnexpectedContact);
  if (from_way) recovery_.set_from(from);
}

void Explorer::UpdateTransit(const ExplorerInputs& in, ExplorerOutputs& out) {
  if (state_ == State::kClosePlane) {
    out.mode = MotionMode::kHold;
    out.target = Vec3::Zero();
    mission_.Close(follow_.leaning_cycles(), *this, out);
    return;
  }
  switch (transit_.Update(in.commanded, in.commanded_tilt, AtRest(in), in.in_contact,
                          in.force.norm())) {
    case Transit::Progress::kHit:
      TransitHit(in, out);
      return;
    case Transit::Progress::kBraking:
      out.mode = MotionMode::kHold;
      out.target = Vec3::Zero();
      return;
    case Transit::Progress::kMoving:
      PositionTarget(transit_.Target(), transit_.capped(), out);
      return;
    case Transit::Progress::kArrivedTouching:
      // Backs off as from a contact met on the way (transit.h).
      PositionTarget(transit_.Target(), transit_.capped(), out);
      TransitHit(in, out);
      return;
    case Transit::Progress::kArrived:
      PositionTarget(transit_.Target(), transit_.capped(), out);
      break;
  }
  transit_.ResetHits();
  mission_.Arrived(*this, out);
}

void Explorer::UpdateRezero(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = Vec3::Zero();
  if (rezero_.Update(in.rezeroing) == Rezero::Progress::kDone)
    mission_.Rezeroed(in.tip, *this, out);
}

void Explorer::UpdateGuarded(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = guarded_.Velocity();
  switch (guarded_.Update(in.tip, in.in_contact)) {
    case GuardedMove::Progress::kMoving:
      return;
    case GuardedMove::Progress::kContact:
      BeginPress(
          guarded_.direction(),
          !TopTouch() && mission_.sweep().follow_started() ? Event::kContactAgain : Event::kContact,
          out);
      return;
    case GuardedMove::Progress::kMaxTravel:
      mission_.MaxTravel(in.tip, *this, out);
      return;
  }
}

void Explorer::BeginBackOff(const Vec3& away, const Vec3& pushing, const Vec3& fallback,
                            double force_n, ExplorerOutputs& out, Event cause) {
  if (cause == Event::kShaftContact) shaft_met_ = true;
  Apply(recovery_.BeginBackOff(state_, commanded_, away, pushing, fallback, force_n, cause,
                               mission_.Zone()),
        out);
}

void Explorer::DropPending() { recorder_.Drop(); }

void Explorer::StopTrapped(ExplorerOutputs& out) {
  trapped_ = true;
  Fire(Event::kTrapped, State::kDone, out);
  out.mode = MotionMode::kHold;
}

void Explorer::BeginEscape(const ExplorerInputs& in, ExplorerOutputs& out, Event cause) {
  Apply(recovery_.BeginEscape(state_, Pose(in), in.force, mission_.Outward(commanded_), cause,
                              mission_.Zone()),
        out);
}

void Explorer::UpdateEscape(const ExplorerInputs& in, ExplorerOutputs& out) {
  Apply(recovery_.UpdateEscape(Pose(in), AtRest(in), in.in_contact, in.force, in.dt,
                               mission_.Outward(commanded_), mission_.Zone()),
        out);
}

void Explorer::BeginBackOff(const Vec3& direction, double force_n, Event cause,
                            PlaneSweep::BackedOffFrom from, ExplorerOutputs& out) {
  BeginBackOff(Vec3::Zero(), Vec3::Zero(), direction, force_n, out, cause);
  recovery_.set_from(from);
}

void Explorer::Planned() { recovery_.Succeeded(); }

void Explorer::Flush() { recorder_.Flush(); }

}  // namespace tactus::explore
