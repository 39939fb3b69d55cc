#include "firmware/core/explore/explorer.h"

#include <cmath>

#include "firmware/core/explore/skill_configs.h"
#include "firmware/core/explore/transitions.h"

namespace tactus::explore {
namespace {

// The commanded motion has stopped: a plan's end (pinned at zero) or a brake's (rounding
// of ~1e-17 m/s left). The step before a jerk-limited stop still moves at ~6e-4 m/s, so
// any threshold between those picks the same step on every platform (the host/target
// equivalence rests on it); 1e-11 m/s is also below the generator's rest (1e-9 of 0.08).
bool AtRest(const ExplorerInputs& in) {
  return in.commanded_velocity.norm() < 1e-11 && in.commanded_tilt_velocity.norm() < 1e-11;
}

// A leaned plane whose follow read this many cycles of undercut (a tip normal an upright tool
// could not follow) is followed by a leaned plane.
constexpr int kLeanOnCycles = 20;

}  // namespace

Status Explorer::Configure(const ExplorerConfig& config) {
  const Status s = config.Validate();
  if (s != Status::kOk) return s;
  // Each skill its share; the first refusal is returned.
  Status skill = recovery_.Configure(config);
  if (skill == Status::kOk) skill = transit_.Configure(TransitConfigOf(config));
  if (skill == Status::kOk) skill = press_.Configure(PressConfigOf(config));
  if (skill == Status::kOk) skill = follow_.Configure(FollowConfigOf(config));
  if (skill == Status::kOk) skill = top_probe_.Configure(TopProbeConfigOf(config));
  if (skill == Status::kOk) skill = sweep_.Configure(SweepConfigOf(config));
  if (skill == Status::kOk) skill = route_.Configure({config.safe_z, LeanConfigOf(config)});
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
  const Transition* t = FindTransition(state_, event, to);
  if (t == nullptr) {
    // Not a transition the table knows: a defect. Stop and hold as a trapped tool does.
    ++unlisted_;
    trapped_ = true;
    state_ = State::kDone;
    out.transitioned = true;
    out.reason = Reason::kNoTransition;
    return;
  }
  state_ = to;
  out.transitioned = t->reason != Reason::kNone;
  out.reason = t->reason;
}

void Explorer::Start(const Vec3& tip) {
  sweep_.Start();
  reading_jumps_ = 0;
  follow_.ResetRun();
  transit_.ResetHits();
  recovery_.Reset();
  phase_ = Phase::kSides;
  pool_.Reset(config_.default_stiffness);
  rise_pool_.Reset(config_.default_stiffness);
  recorder_.Clear();
  undercut_.Reset();
  route_.Reset();
  trapped_ = false;
  unlisted_ = 0;
  top_contacts_ = 0;
  const Eigen::Vector2d start =
      config_.centre_guess + config_.search_radius * Dir(config_.start_azimuth);
  ExplorerOutputs ignored;
  commanded_ = tip;
  route_.FirstApproach(tip, start, config_.planes.first_z, Zone(), transit_);
  BeginTransit(State::kTransit, Event::kStart, ignored);
}

void Explorer::Stop() {
  ExplorerOutputs ignored;
  Fire(Event::kStop, State::kIdle, ignored);
}

void Explorer::LeanedWay() { route_.ToLeanedPlane(commanded_, sweep_, wrist_, Zone(), transit_); }

Vec3 Explorer::Outward() const { return sweep_.Outward(commanded_); }

NearZone Explorer::Zone() const { return {sweep_.centre(), config_.search_radius, config_.safe_z}; }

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

void Explorer::BeginPress(const Vec3& direction, Event event, ExplorerOutputs& out) {
  // A top touch presses on a face that looks up; a side press that meets one is above the
  // sides.
  const bool top = state_ == State::kTopMove;
  press_.Begin(direction, commanded_, guarded_.start(),
               guarded_.travel() + config_.max_press_travel, !top);
  off_tip_.Reset();
  Fire(event, top ? State::kTopPress : State::kPress, out);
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
    route_.Adopt(transit_);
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
  if (phase_ == Phase::kSides &&
      (state_ == State::kGuardedMove || state_ == State::kReacquire || state_ == State::kSearch ||
       state_ == State::kPress || state_ == State::kFollow)) {
    // A plane that goes on for longer than this is not closing (a follow round a sphere's
    // underside whose normal never turned went on for 340 s in the property runs).
    if (sweep_.Tick(in.dt)) {
      GiveUpPlane(out, Event::kPlaneGivenUp);
      return;
    }
  }
  switch (state_) {
    case State::kIdle:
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
                                    follow_.last_normal(), Outward(), Zone()),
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
      BackedOff(out);
      return;
    case Recovery::Step::kEscaped:
      // Out. The place it got stuck in is left, as after any back-off there.
      PositionTarget(recovery_.target(), true, out);
      if (phase_ == Phase::kTop) {
        NextTopPoint(Event::kEscaped, out);
        return;
      }
      sweep_.RiseWide();
      GiveUpPlane(out, Event::kEscaped);
      return;
  }
}

// A back-off ended clear: what comes after it, from what it backed off from.
void Explorer::BackedOff(ExplorerOutputs& out) {
  if (phase_ == Phase::kTop) {
    NextTopPoint(Event::kBackedOff, out);
    return;
  }
  const Event why = recovery_.backoff_cause();
  const bool out_of_reach = why == Event::kShaftContact || why == Event::kUndercut;
  switch (sweep_.BackedOff(recovery_.from(), out_of_reach)) {
    case PlaneSweep::AfterBackOff::kSearchHere:
      BeginRezero(State::kRezero, Event::kBackedOff, out);
      return;
    case PlaneSweep::AfterBackOff::kReplan:
      PlanNext(out, Event::kBackedOff);
      return;
    case PlaneSweep::AfterBackOff::kUnreachable:
      GiveUpPlane(out, Event::kBackedOff, false);
      return;
    case PlaneSweep::AfterBackOff::kGiveUp:
      GiveUpPlane(out, Event::kBackedOff);
      return;
    case PlaneSweep::AfterBackOff::kLeanOut:
      LeanedWay();
      BeginTransit(State::kTransit, Event::kLeanOut, out);
      return;
  }
}

void Explorer::TransitHit(const ExplorerInputs& in, ExplorerOutputs& out) {
  const bool to_plane = state_ == State::kTransit && phase_ == Phase::kSides;
  // The last leg of a move to a plane runs in at the plane's z (the first approach's last
  // leg is its descent).
  const bool at_plane =
      to_plane && transit_.last_leg() && std::abs(transit_.Target().z() - in.commanded.z()) < 1e-4;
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
  if (at_plane) {
    recovery_.set_from(PlaneSweep::BackedOffFrom::kSearchHere);
  } else if (to_plane) {
    recovery_.set_from(PlaneSweep::BackedOffFrom::kWay);
  }
}

void Explorer::UpdateTransit(const ExplorerInputs& in, ExplorerOutputs& out) {
  if (state_ == State::kClosePlane) {
    ClosePlane(out);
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
  if (state_ == State::kTransit) {
    sweep_.Arrived();
    BeginRezero(State::kRezero, Event::kArrived, out);
  } else if (state_ == State::kTopTransit) {
    // Re-zeroed before each touch: an axial contact's position rests on the torque alone,
    // and the torque drifts (about 1.2 mN*m per minute).
    BeginRezero(State::kTopRezero, Event::kArrived, out);
  } else {
    Fire(Event::kArrived, State::kDone, out);
  }
}

void Explorer::UpdateRezero(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = Vec3::Zero();
  if (rezero_.Update(in.rezeroing) != Rezero::Progress::kDone) return;
  if (state_ == State::kTopRezero) {
    BeginGuarded(State::kTopMove, -Vec3::UnitZ(), top_probe_.travel(), in.tip, Event::kRezeroed,
                 out);
    return;
  }
  const Eigen::Vector2d to = sweep_.centre() - in.tip.head<2>();
  BeginGuarded(State::kGuardedMove, At(to, 0.0), to.norm() + 0.002, in.tip, Event::kRezeroed, out);
}

void Explorer::UpdateGuarded(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = guarded_.Velocity();
  switch (guarded_.Update(in.tip, in.in_contact)) {
    case GuardedMove::Progress::kMoving:
      return;
    case GuardedMove::Progress::kContact:
      BeginPress(guarded_.direction(),
                 !TopTouch() && sweep_.follow_started() ? Event::kContactAgain : Event::kContact,
                 out);
      return;
    case GuardedMove::Progress::kMaxTravel:
      break;
  }
  if (TopTouch()) {
    NextTopPoint(Event::kTopMissed, out);
    return;
  }
  if (state_ == State::kReacquire) {
    const Eigen::Vector2d to = sweep_.SearchCentre() - in.tip.head<2>();
    BeginGuarded(State::kSearch, At(to, 0.0), to.norm() + 0.002, in.tip, Event::kMaxTravel, out);
    return;
  }
  if (state_ == State::kSearch || sweep_.planner().current_contacts() > 0) {
    GiveUpPlane(out, Event::kMaxTravel);
    return;
  }
  sweep_.planner().MarkEmpty();
  PlanNext(out, Event::kPlaneEmpty);
}

void Explorer::UpdatePress(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = press_.Velocity();
  const Vec3& direction = press_.direction();
  if (OffTip(in)) {
    DropPending();
    BeginBackOff(in.force, direction, -direction, in.force.norm(), out, Event::kShaftContact);
    return;
  }
  if (Undercut(in, out)) return;
  const Press::Progress progress = press_.Update(in);
  if (progress == Press::Progress::kPressing) return;
  if (TopTouch() && progress != Press::Progress::kReached) {
    // A top touch that lost its contact, was held short or went too far: missed.
    NextTopPoint(Event::kTopMissed, out);
    return;
  }
  switch (progress) {
    case Press::Progress::kPressing:
      return;
    case Press::Progress::kLost:
    case Press::Progress::kOvershot:
      BeginGuarded(State::kReacquire, direction, config_.reacquire_travel, in.tip,
                   Event::kContactLost, out);
      return;
    case Press::Progress::kHeld:  // a touch that missed
      BeginBackOff(in.force, direction, -direction, in.force.norm(), out, Event::kContactLost);
      return;
    case Press::Progress::kTopFace:
      // Touching a face that looks up (or down), not a side: this z is above the object's
      // sides here. The plane counts as empty; the top is probed from above.
      sweep_.planner().MarkEmpty();
      PlanNext(out, Event::kTopFace);
      return;
    case Press::Progress::kReached:
      break;
  }
  if (press_.measured_stiffness() > 0.0) {
    pool_.Add(press_.measured_stiffness());
  } else if (press_.rise_stiffness() > 0.0) {
    rise_pool_.Add(press_.rise_stiffness());
  }
  if (TopTouch()) {
    dwell_.Begin(config_.top_dwell_cycles);
    Fire(Event::kForceReached, State::kDwell, out);
    UpdateDwell(in, out);
    return;
  }
  Fire(Event::kForceReached, State::kFollow, out);
  if (!sweep_.follow_started()) {
    sweep_.StartFollow();
    follow_.BeginPlane(in.tip, lean().leaned() ? lean().sense() : 1);
    follow_.SetPlaneLimits(lean().undercut_normal_z(), 0.0);
  }
  follow_.Resume(in.tip, in.tip_normal, press_.top_face_cycles());
}

void Explorer::UpdateDwell(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kHold;
  out.target = Vec3::Zero();
  if (OffTip(in)) {
    DropPending();
    BeginBackOff(in.force, press_.direction(), -press_.direction(), in.force.norm(), out,
                 Event::kShaftContact);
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
      NextTopPoint(Event::kTopMissed, out);
      return;
    case Dwell::Progress::kDone:
      break;
  }
  if (dwell_.solved()) {
    RecordAt(dwell_.point(), dwell_.normal(), dwell_.force(), in.tip, out);
    ++top_contacts_;
  }
  NextTopPoint(Event::kTopContact, out);
}

void Explorer::UpdateFollow(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  if (OffTip(in)) {
    DropPending();
    BeginBackOff(in.force, Vec3::Zero(), Outward(), in.force.norm(), out, Event::kShaftContact);
    return;
  }
  if (Undercut(in, out)) return;
  if (lean().leaned()) {
    const Eigen::Vector2d centre = sweep_.SearchCentre();
    lean().Track(in.tip, centre, in.wrist);
    follow_.SetPlaneLimits(lean().undercut_normal_z(), lean().SpeedCap(in.tip, centre));
  }
  const Follow::Progress progress = follow_.Update(in, pool_.value(), sweep_.planner().current_z());
  out.target = follow_.velocity();
  switch (progress) {
    case Follow::Progress::kFollowing:
      if (follow_.record()) Record(in, out);
      return;
    case Follow::Progress::kLost:
      LoseSurface(in, out);
      return;
    case Follow::Progress::kReadingJumped:
      // The presses' pooled stiffness describes the old reading: the next press starts the
      // pool again.
      ++reading_jumps_;
      pool_.Restart();
      rise_pool_.Restart();
      LeaveAndRezero(in, out, Event::kReadingJumped);
      return;
    case Follow::Progress::kFaint:
      // The detector still reads a contact, so a re-acquire would take the drift for the
      // surface again: back off, re-zero, and search for the surface from there.
      LeaveAndRezero(in, out, Event::kFaint);
      return;
    case Follow::Progress::kTopFace:
      sweep_.planner().MarkEmpty();
      PlanNext(out, Event::kTopFace);
      return;
    case Follow::Progress::kRound:
      break;
  }
  if (follow_.record()) Record(in, out);
  // Round: brake, and close the plane and plan the next on the transit's first cycle, so
  // that the follow's work and the plane's are not one control step (the costliest on the
  // M7: docs/target.md).
  out.mode = MotionMode::kHold;
  out.target = Vec3::Zero();
  BeginTransit(State::kClosePlane, Event::kPlaneClosed, out);
  transit_.Clear();
}

void Explorer::ClosePlane(ExplorerOutputs& out) {
  out.mode = MotionMode::kHold;
  out.target = Vec3::Zero();
  if (sweep_.planner().Close() != Status::kOk) {
    GiveUpPlane(out, Event::kPlaneGivenUp);
    return;
  }
  recorder_.Flush();
  if (lean().leaned() && follow_.leaning_cycles() >= kLeanOnCycles) sweep_.LeanNext();
  PlanNext(out, Event::kPlanned);
}

bool Explorer::CountLoss(ExplorerOutputs& out) {
  if (!sweep_.CountLoss()) return false;
  GiveUpPlane(out, Event::kPlaneGivenUp);
  return true;
}

void Explorer::LoseSurface(const ExplorerInputs& in, ExplorerOutputs& out) {
  if (CountLoss(out)) return;
  BeginGuarded(State::kReacquire, -follow_.last_normal(), config_.reacquire_travel, in.tip,
               Event::kContactLost, out);
}

void Explorer::LeaveAndRezero(const ExplorerInputs& in, ExplorerOutputs& out, Event cause) {
  if (CountLoss(out)) return;
  // Out along the last firm contact's normal (the follow keeps it under a faint force), not
  // along the faint reading: backing off along a drift drove the tip into a sphere (9.6 N),
  // and the plane's centre can be far off early in the first plane.
  BeginBackOff(Vec3::Zero(), Vec3::Zero(), follow_.last_normal(), in.force.norm(), out, cause);
  recovery_.set_from(PlaneSweep::BackedOffFrom::kSearchHere);
}

bool Explorer::OffTip(const ExplorerInputs& in) {
  return off_tip_.Update(in.in_contact, in.contact_status);
}

void Explorer::Record(const ExplorerInputs& in, ExplorerOutputs& out) {
  RecordAt(in.contact_point, in.tip_normal, in.normal_force, in.tip, out);
}

void Explorer::RecordAt(const Vec3& contact_point, const Vec3& tip_normal, double normal_force,
                        const Vec3& tip_centre, ExplorerOutputs& out) {
  const bool top = TopTouch();
  const ContactPoint c =
      recorder_.Make(contact_point, tip_normal, normal_force, DeformationStiffness(),
                     top ? kTopPlane : static_cast<std::uint16_t>(sweep_.planner().count()));
  if (!top) sweep_.planner().AddContact(c.point, tip_centre);
  // A top touch goes out at once: nothing of the shaft to wait for.
  if (recorder_.Hold(c, top, out.contact)) out.record = true;
}

void Explorer::BeginBackOff(const Vec3& away, const Vec3& pushing, const Vec3& fallback,
                            double force_n, ExplorerOutputs& out, Event cause) {
  Apply(recovery_.BeginBackOff(state_, commanded_, away, pushing, fallback, force_n, cause, Zone()),
        out);
}

void Explorer::DropPending() { recorder_.Drop(); }

bool Explorer::Undercut(const ExplorerInputs& in, ExplorerOutputs& out) {
  // Judged on a firm force only, and with the tilt lasting longer until the follow has
  // settled (explore/contact_checks.h): the three explore-table bottle planes read as
  // undercuts as a press began without it; not judging at all until then let a mug's shaft
  // touch and record 6 points in the generated property runs, asking twice the tilt a vase's 7.
  const bool settled = state_ == State::kFollow && follow_.elapsed_s() > config_.jump_settle_s;
  const bool judged = phase_ == Phase::kSides && !TopTouch() && in.in_contact &&
                      in.contact_status == Status::kOk &&
                      in.normal_force >= 0.5 * config_.force_setpoint_n;
  undercut_.Configure(config_.undercut_cycles, lean().undercut_normal_z());
  if (!undercut_.Update(judged, in.tip_normal.z(), settled)) return false;
  DropPending();
  // Out, away from the surface (the reading's direction is the surface's), never up into
  // what leans over the tip.
  const Vec3 away = Horizontal(-in.tip_normal);
  BeginBackOff(Vec3::Zero(), Vec3::Zero(), away.norm() > 1e-6 ? away : Outward(), in.force.norm(),
               out, Event::kUndercut);
  return true;
}

void Explorer::StopTrapped(ExplorerOutputs& out) {
  trapped_ = true;
  Fire(Event::kTrapped, State::kDone, out);
  out.mode = MotionMode::kHold;
}

void Explorer::BeginEscape(const ExplorerInputs& in, ExplorerOutputs& out, Event cause) {
  Apply(recovery_.BeginEscape(state_, Pose(in), in.force, Outward(), cause, Zone()), out);
}

void Explorer::UpdateEscape(const ExplorerInputs& in, ExplorerOutputs& out) {
  Apply(recovery_.UpdateEscape(Pose(in), AtRest(in), in.in_contact, in.force, in.dt, Outward(),
                               Zone()),
        out);
}

void Explorer::GiveUpPlane(ExplorerOutputs& out, Event event, bool counts) {
  recorder_.Flush();
  if (sweep_.GiveUp(counts)) {
    StartTopProbe(event, out);
  } else {
    PlanNext(out, event);
  }
}

void Explorer::PlanNext(ExplorerOutputs& out, Event event) {
  recovery_.Succeeded();
  recorder_.Flush();
  const Eigen::Vector2d centre_before = sweep_.centre();
  if (!sweep_.NextPlane()) {
    StartTopProbe(event, out);
    return;
  }
  route_.ToPlane(commanded_, centre_before, sweep_, wrist_, Zone(), transit_);
  BeginTransit(State::kTransit, event, out);
}

void Explorer::StartTopProbe(Event event, ExplorerOutputs& out) {
  phase_ = Phase::kTop;
  recorder_.Flush();
  const Vec3 tip = commanded_;
  const PlanePlanner& planner = sweep_.planner();
  if (planner.count() == 0) {
    route_.Up(commanded_, sweep_.centre(), Zone(), transit_);
    BeginTransit(State::kRetract, event, out);
    return;
  }
  top_probe_.Begin(planner.plane(planner.count() - 1), planner.empty_z(), tip.z());
  NextTopPoint(event, out);
}

void Explorer::NextTopPoint(Event event, ExplorerOutputs& out) {
  const bool more = route_.ToTopPoint(commanded_, sweep_.centre(), top_probe_, Zone(), transit_);
  BeginTransit(more ? State::kTopTransit : State::kRetract, event, out);
}

}  // namespace tactus::explore
