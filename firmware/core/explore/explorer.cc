#include "firmware/core/explore/explorer.h"

#include <cmath>

namespace tactus::explore {
namespace {

// The commanded motion has stopped: a plan's end (pinned at zero) or a brake's (rounding
// of ~1e-17 m/s left). The step before a jerk-limited stop still moves at ~6e-4 m/s, so
// any threshold between those picks the same step on every platform (the host/target
// equivalence rests on it); 1e-11 m/s is also below the generator's rest (1e-9 of 0.08).
bool AtRest(const ExplorerInputs& in) { return in.commanded_velocity.norm() < 1e-11; }

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

Vec3 Horizontal(const Vec3& v) { return {v.x(), v.y(), 0.0}; }
// The signed angle from horizontal unit a to b. A follow's normal turns by hundredths of a
// radian a cycle: there the series of asin on the cross product (error below 1e-13 rad at
// 0.05 rad) spares the M7's software atan2 every cycle.
double TurnBetween(const Vec3& a, const Vec3& b) {
  const double s = a.x() * b.y() - a.y() * b.x();
  const double c = a.x() * b.x() + a.y() * b.y();
  if (c > 0.0 && std::abs(s) < 0.05) {
    const double s2 = s * s;
    return s * (1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0))));
  }
  return std::atan2(s, c);
}

Vec3 At(const Eigen::Vector2d& xy, double z) { return {xy.x(), xy.y(), z}; }
Eigen::Vector2d Dir(double azimuth) { return {std::cos(azimuth), std::sin(azimuth)}; }

// Transits that meet the object again before one arrives (the way up from under a bottle's
// wide top blocked, each back-off pushed down and the next transit up into it again: a run
// that went on 850 s): past this many it escapes along the free path; past twice as many it
// stops trapped.
constexpr int kMaxTransitHits = 6;
// Planes left as out of reach before the sides are given up for the top probe (a bowl's
// undercut side, from its foot to its rim, 15 mm apart).
constexpr int kMaxUnreachablePlanes = 40;
// A guarded move down ends this far above the floor: the force guard slows a motion towards
// the floor in proportion to what is left of it, so the floor itself is reached only after
// ever more time (a ring's hole took the top probe 400 s to the table).
constexpr double kFloorArrival = 0.0005;  // m

}  // namespace

const char* StateName(State s) {
  switch (s) {
    case State::kIdle:
      return "idle";
    case State::kTransit:
      return "transit";
    case State::kRezero:
      return "rezero";
    case State::kGuardedMove:
      return "guarded_move";
    case State::kPress:
      return "press";
    case State::kFollow:
      return "follow";
    case State::kReacquire:
      return "reacquire";
    case State::kSearch:
      return "search";
    case State::kBackOff:
      return "back_off";
    case State::kEscape:
      return "escape";
    case State::kDone:
      return "done";
  }
  return "unknown";
}

const char* ReasonName(Reason r) {
  switch (r) {
    case Reason::kNone:
      return "none";
    case Reason::kStarted:
      return "started";
    case Reason::kArrived:
      return "arrived";
    case Reason::kRezeroed:
      return "rezeroed";
    case Reason::kContact:
      return "contact";
    case Reason::kMaxTravel:
      return "max_travel";
    case Reason::kForceReached:
      return "force_reached";
    case Reason::kContactLost:
      return "contact_lost";
    case Reason::kReacquired:
      return "reacquired";
    case Reason::kPlaneClosed:
      return "plane_closed";
    case Reason::kPlaneGivenUp:
      return "plane_given_up";
    case Reason::kNoObject:
      return "no_object";
    case Reason::kTopFound:
      return "top_found";
    case Reason::kTopContact:
      return "top_contact";
    case Reason::kTopMissed:
      return "top_missed";
    case Reason::kShaftContact:
      return "shaft_contact";
    case Reason::kUnexpectedContact:
      return "unexpected_contact";
    case Reason::kBackedOff:
      return "backed_off";
    case Reason::kStopped:
      return "stopped";
    case Reason::kFinished:
      return "finished";
    case Reason::kReadingJumped:
      return "reading_jumped";
    case Reason::kUndercut:
      return "undercut";
    case Reason::kEscaped:
      return "escaped";
    case Reason::kTrapped:
      return "trapped";
  }
  return "unknown";
}

Status ExplorerConfig::Validate() const {
  const Status planes_ok = planes.Validate();
  if (planes_ok != Status::kOk) return planes_ok;
  const double positive[] = {search_radius,
                             tip_radius,
                             guarded_speed,
                             press_speed,
                             near_transit_speed,
                             force_setpoint_n,
                             force_gain,
                             tangent_speed,
                             curvature_radius_ref,
                             gain_reference_stiffness,
                             force_integral_gain,
                             record_spacing,
                             clearance,
                             reacquire_travel,
                             backoff_distance,
                             max_press_travel,
                             close_distance,
                             default_stiffness,
                             weak_contact_n,
                             weak_contact_s,
                             max_plane_s,
                             undercut_normal_z,
                             escape_distance,
                             path_spacing};
  for (double v : positive) {
    if (!std::isfinite(v)) return Status::kNotFinite;
    if (v <= 0.0) return Status::kInvalidArgument;
  }
  for (double v : {jump_floor_n, jump_stiffness_margin, jump_settle_s}) {  // 0 allowed
    if (!std::isfinite(v)) return Status::kNotFinite;
    if (v < 0.0) return Status::kInvalidArgument;
  }
  if (!centre_guess.allFinite() || !std::isfinite(start_azimuth) || !std::isfinite(safe_z) ||
      !std::isfinite(floor_z))
    return Status::kNotFinite;
  if (safe_z <= planes.first_z || top_probe_points < 1 || top_probe_points > 16 ||
      top_dwell_cycles < 1 || top_dwell_cycles > 1000 || max_losses_per_plane < 1 ||
      max_transit_replans < 0 || undercut_cycles < 1 || pending_points < 0 ||
      pending_points > PendingContacts::kCapacity || max_escapes < 1 || floor_z >= safe_z)
    return Status::kInvalidArgument;
  return Status::kOk;
}

Status Explorer::Configure(const ExplorerConfig& config) {
  const Status s = config.Validate();
  if (s != Status::kOk) return s;
  const Status escape = escape_.Configure(
      {config.escape_distance, config.max_escapes, config.path_spacing, config.force_setpoint_n});
  if (escape != Status::kOk) return escape;
  const Status backoff =
      backoff_.Configure({config.backoff_distance, config.floor_z, config.force_setpoint_n});
  if (backoff != Status::kOk) return backoff;
  const Status transit = transit_.Configure({config.force_setpoint_n});
  if (transit != Status::kOk) return transit;
  config_ = config;
  stiffness_ = config.default_stiffness;
  state_ = State::kIdle;
  pending_.SetDelay(config.pending_points);
  force_loop_.set_gains({config.force_setpoint_n, config.force_gain, config.force_integral_gain,
                         config.gain_reference_stiffness});
  return Status::kOk;
}

void Explorer::Enter(State s, Reason r, ExplorerOutputs& out) {
  state_ = s;
  out.transitioned = true;
  out.reason = r;
}

void Explorer::Start(const Vec3& tip) {
  planner_.Reset(config_.planes);
  plane_losses_ = 0;
  reading_jumps_ = 0;
  largest_step_fraction_ = 0.0;
  plane_s_ = 0.0;
  transit_replans_ = 0;
  transit_hits_ = 0;
  wide_rise_ = false;
  backoff_in_transit_ = false;
  backoff_at_plane_ = false;
  phase_ = Phase::kSides;
  stiffness_ = config_.default_stiffness;
  stiffest_ = 0.0;
  presses_ = 0;
  planes_given_up_ = 0;
  escape_.Reset();
  pending_.Clear();
  undercut_cycles_ = 0;
  trapped_ = false;
  unreachable_ = 0;
  contacts_dropped_ = 0;
  top_contacts_ = 0;
  plane_started_ = false;
  plane_centroid_ = config_.centre_guess;
  const Eigen::Vector2d start =
      config_.centre_guess + config_.search_radius * Dir(config_.start_azimuth);
  ExplorerOutputs ignored;
  commanded_ = tip;
  last_tip_ = tip;
  transit_.Clear();
  AddWaypoint({tip.x(), tip.y(), std::fmax(tip.z(), config_.safe_z)});
  AddWaypoint(At(start, config_.safe_z));
  AddWaypoint(At(start, config_.planes.first_z));
  BeginTransit(After::kRezeroThenSearch, ignored, Reason::kStarted);
}

void Explorer::Stop() {
  ExplorerOutputs ignored;
  Enter(State::kIdle, Reason::kStopped, ignored);
}

void Explorer::AddWaypoint(const Vec3& p) {
  if (transit_.count() >= Transit::kMaxWaypoints) return;
  // The leg from the previous waypoint (the tip's position for the first).
  const Vec3& from = transit_.count() > 0 ? transit_.Last() : commanded_;
  transit_.Add(p, Near(p) || (Near(from) && p.z() < config_.safe_z - 1e-3));
}

Vec3 Explorer::Outward() const {
  const Eigen::Vector2d centre =
      planner_.current_contacts() >= 3 ? planner_.CurrentCentroid() : plane_centroid_;
  const Eigen::Vector2d out = commanded_.head<2>() - centre;
  return out.norm() > 1e-6 ? Vec3(out.x(), out.y(), 0.0).normalized() : Vec3(Vec3::UnitZ());
}

bool Explorer::Near(const Vec3& p) const {
  return p.z() < config_.safe_z - 1e-3 &&
         (p.head<2>() - plane_centroid_).norm() < config_.search_radius - 1e-3;
}

void Explorer::PositionTarget(const Vec3& target, bool capped, ExplorerOutputs& out) const {
  out.mode = MotionMode::kPosition;
  out.target = target;
  out.speed_cap = capped ? config_.near_transit_speed : 0.0;
}

void Explorer::BeginTransit(After after, ExplorerOutputs& out, Reason reason) {
  after_ = after;
  // Where a re-zero comes next, the tip must arrive free.
  transit_.Begin(after == After::kRezeroThenSearch || after == After::kTopProbe);
  Enter(State::kTransit, reason, out);
}

void Explorer::BeginGuarded(State s, const Vec3& direction, double travel, const Vec3& from,
                            ExplorerOutputs& out, Reason reason) {
  direction_ = direction.normalized();
  move_start_ = from;
  max_travel_ = travel;
  if (direction_.z() < 0.0)
    max_travel_ = std::fmin(travel, (from.z() - config_.floor_z - kFloorArrival) / -direction_.z());
  lost_cycles_ = 0;
  Enter(s, reason, out);
}

void Explorer::BeginPress(const Vec3& direction, ExplorerOutputs& out) {
  direction_ = direction.normalized();
  fit_.Reset();
  top_face_cycles_ = 0;
  settled_cycles_ = 0;
  travel_primed_ = false;
  dwelling_ = false;
  along_sum_ = 0.0;
  press_start_ = commanded_;
  press_s_ = 0.0;
  lost_cycles_ = 0;
  off_tip_cycles_ = 0;
  Enter(State::kPress, Reason::kContact, out);
}

ExplorerOutputs Explorer::Update(const ExplorerInputs& in) {
  ExplorerOutputs out;
  commanded_ = in.commanded;
  now_ns_ = in.now_ns;
  point_sigma_ = in.point_sigma;
  // Where the tip went (an escape retraces it, so not while it does: its points are indexed
  // from the newest).
  if (state_ != State::kIdle && state_ != State::kDone && state_ != State::kEscape)
    escape_.Remember(in.commanded);
  UpdateState(in, out);
  // A held contact goes out when this update recorded none.
  ContactPoint released;
  if (!out.record && pending_.Release(released)) {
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
    plane_s_ += in.dt;
    if (plane_s_ > config_.max_plane_s) {
      GiveUpPlane(out, Reason::kPlaneGivenUp);
      return;
    }
  }
  switch (state_) {
    case State::kIdle:
    case State::kDone:
      out.mode = MotionMode::kHold;
      break;
    case State::kTransit:
      UpdateTransit(in, out);
      break;
    case State::kRezero:
      out.mode = MotionMode::kVelocity;
      out.target = Vec3::Zero();
      if (++rezero_cycles_ > 2 && !in.rezeroing && top_probe_) {
        BeginGuarded(State::kGuardedMove, -Vec3::UnitZ(), top_z_ - top_floor_z_, in.tip, out,
                     Reason::kRezeroed);
      } else if (rezero_cycles_ > 2 && !in.rezeroing) {
        const Eigen::Vector2d to = plane_centroid_ - in.tip.head<2>();
        BeginGuarded(State::kGuardedMove, At(to, 0.0), to.norm() + 0.002, in.tip, out,
                     Reason::kRezeroed);
      }
      break;
    case State::kGuardedMove:
    case State::kReacquire:
    case State::kSearch:
      UpdateGuarded(in, out);
      break;
    case State::kPress:
      UpdatePress(in, out);
      break;
    case State::kFollow:
      UpdateFollow(in, out);
      break;
    case State::kEscape:
      UpdateEscape(in, out);
      break;
    case State::kBackOff: {
      const BackOff::Progress progress =
          backoff_.Update(in.commanded, AtRest(in), in.in_contact, in.force.norm(), in.dt);
      if (progress == BackOff::Progress::kWedged) {
        BeginEscape(in, out, Reason::kUnexpectedContact);
        break;
      }
      PositionTarget(backoff_.Target(), backoff_capped_, out);
      if (progress == BackOff::Progress::kMoving) break;
      if (progress == BackOff::Progress::kStillTouching) {
        BeginBackOff(in.force, Vec3::Zero(), last_normal_, in.force.norm(), out, backoff_reason_);
        break;
      }
      BackedOff(out);
      break;
    }
  }
}

// A back-off ended clear: what comes after it, from what it backed off from.
void Explorer::BackedOff(ExplorerOutputs& out) {
  if (phase_ == Phase::kTop) {
    NextTopPoint(out);
    return;
  }
  if (backoff_at_plane_) {
    // The surface is nearer than the planes below said: search for it from here.
    out.request_rezero = true;
    rezero_cycles_ = 0;
    Enter(State::kRezero, Reason::kBackedOff, out);
    return;
  }
  // Something sticks out where the planes have not been (an overhang over a shaft
  // contact, a wider object above): the next rise goes up at the search radius.
  wide_rise_ = true;
  if (backoff_in_transit_ && transit_replans_ < config_.max_transit_replans) {
    // Hit on the way to a plane that was never reached: that says nothing about the
    // plane, so it is planned again (marking it empty put the top too low).
    ++transit_replans_;
    PlanNext(out);
    out.reason = Reason::kBackedOff;
  } else if (backoff_reason_ == Reason::kShaftContact || backoff_reason_ == Reason::kUndercut) {
    // The object is there, out of this tool's reach: not an empty plane (marking it so
    // put the top below a bowl's rim), and the run goes on above it.
    ++unreachable_;
    planner_.MarkUnreachable();
    GiveUpPlane(out, Reason::kBackedOff, false);
  } else {
    GiveUpPlane(out, Reason::kBackedOff);
  }
}

void Explorer::TransitHit(const ExplorerInputs& in, ExplorerOutputs& out) {
  const bool to_plane = after_ == After::kRezeroThenSearch && phase_ == Phase::kSides;
  // The last leg of a move to a plane runs in at the plane's z (the first approach's last
  // leg is its descent).
  const bool at_plane =
      to_plane && transit_.last_leg() && std::abs(transit_.Target().z() - in.commanded.z()) < 1e-4;
  if (++transit_hits_ > 2 * kMaxTransitHits) {
    StopTrapped(out);
    return;
  }
  if (transit_hits_ > kMaxTransitHits) {
    BeginEscape(in, out, Reason::kUnexpectedContact);
    return;
  }
  // (Not against the motion: leaving a touch, the surface pushes along it.)
  BeginBackOff(in.force, Vec3::Zero(), -in.commanded_velocity, in.force.norm(), out,
               Reason::kUnexpectedContact);
  backoff_in_transit_ = to_plane && !at_plane;
  backoff_at_plane_ = at_plane;
}

void Explorer::UpdateTransit(const ExplorerInputs& in, ExplorerOutputs& out) {
  if (after_ == After::kClosePlane) {
    ClosePlane(out);
    return;
  }
  switch (transit_.Update(in.commanded, AtRest(in), in.in_contact, in.force.norm())) {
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
  transit_hits_ = 0;
  switch (after_) {
    case After::kRezeroThenSearch:
      transit_replans_ = 0;
      out.request_rezero = true;
      rezero_cycles_ = 0;
      Enter(State::kRezero, Reason::kArrived, out);
      break;
    case After::kTopProbe:
      // Re-zeroed before each touch: an axial contact's position rests on the torque alone,
      // and the torque drifts (about 1.2 mN*m per minute).
      top_probe_ = true;
      out.request_rezero = true;
      rezero_cycles_ = 0;
      Enter(State::kRezero, Reason::kArrived, out);
      break;
    case After::kPlan:
      PlanNext(out);
      break;
    case After::kFinish:
      Enter(State::kDone, Reason::kFinished, out);
      break;
    case After::kClosePlane:  // handled as the transit begins
      break;
  }
}

void Explorer::UpdateGuarded(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = config_.guarded_speed * direction_;
  if (in.in_contact) {
    BeginPress(direction_, out);
    if (!top_probe_ && plane_started_) out.reason = Reason::kReacquired;
    return;
  }
  const double travel = (in.tip - move_start_).dot(direction_);
  if (travel < max_travel_) return;
  if (top_probe_) {
    NextTopPoint(out);
    out.reason = Reason::kTopMissed;
    return;
  }
  if (state_ == State::kReacquire) {
    const Eigen::Vector2d centre =
        planner_.current_contacts() >= 3 ? planner_.CurrentCentroid() : plane_centroid_;
    const Eigen::Vector2d to = centre - in.tip.head<2>();
    BeginGuarded(State::kSearch, At(to, 0.0), to.norm() + 0.002, in.tip, out, Reason::kMaxTravel);
    return;
  }
  if (state_ == State::kSearch || planner_.current_contacts() > 0) {
    GiveUpPlane(out, Reason::kMaxTravel);
    return;
  }
  planner_.MarkEmpty();
  out.reason = Reason::kNoObject;
  PlanNext(out);  // kTopFound when that settles the top
}

void Explorer::UpdatePress(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  out.target = config_.press_speed * direction_;
  if (OffTip(in)) {
    DropPending();
    BeginBackOff(in.force, direction_, -direction_, in.force.norm(), out, Reason::kShaftContact);
    return;
  }
  if (Undercut(in, out)) return;
  if (!in.in_contact) {
    if (++lost_cycles_ < 3) return;
    if (top_probe_) {
      NextTopPoint(out);
      out.reason = Reason::kTopMissed;
      return;
    }
    BeginGuarded(State::kReacquire, direction_, config_.reacquire_travel, in.tip, out,
                 Reason::kContactLost);
    return;
  }
  lost_cycles_ = 0;
  // A press that cannot reach the setpoint in twice the time its travel takes is held (the
  // table under a top probe in a ring's hole, the force guard between two walls): left as a
  // touch that missed.
  press_s_ += in.dt;
  if (!dwelling_ && press_s_ > 2.0 * config_.max_press_travel / config_.press_speed) {
    if (top_probe_) {
      NextTopPoint(out);
      out.reason = Reason::kTopMissed;
    } else {
      BeginBackOff(in.force, direction_, -direction_, in.force.norm(), out, Reason::kContactLost);
    }
    return;
  }
  if (dwelling_) {
    Dwell(in, out);
    return;
  }
  const bool solved = in.contact_status == Status::kOk;
  const double fn = solved ? in.normal_force : in.force.norm();
  if (solved) {
    // Travel into the surface along its normal, against the normal force.
    const double along = in.tip_normal.dot(direction_);
    // The force comes through the conditioner's low-pass: lag the travel by the same
    // filter, or the fit reads the lag as softness.
    const double travel = (in.tip - press_start_).dot(direction_);
    if (fit_.count() == 0 && !travel_primed_) {
      travel_filtered_ = travel;
      travel_primed_ = true;
    }
    const double tau = config_.force_filter_time_constant_s;
    travel_filtered_ +=
        (tau > 0.0 ? 1.0 - std::exp(-in.dt / tau) : 1.0) * (travel - travel_filtered_);
    if (along > 0.2 && fn > 0.25 && fn < 1.05 * config_.force_setpoint_n) {
      fit_.Add(travel_filtered_, fn);
      along_sum_ += along;
    }
  }
  top_face_cycles_ =
      !top_probe_ && solved && std::abs(in.tip_normal.z()) > config_.top_face_normal_z
          ? top_face_cycles_ + 1
          : 0;
  if (top_face_cycles_ >= 5) {
    // Touching a face that looks up (or down), not a side: this z is above the object's
    // sides here. The plane counts as empty; the top is probed from above.
    planner_.MarkEmpty();
    PlanNext(out);
    out.reason = Reason::kNoObject;
    return;
  }
  if (fn >= config_.force_setpoint_n) {
    // Force against travel along the press is k times the cosine between the press and
    // the normal; presses are pooled (a running mean) against the fit's noise.
    fit_samples_ = fit_.count();
    const double slope = fit_.Stiffness(0.0);
    if (slope > 0.0 && along_sum_ > 0.0) {
      const double k = slope / (along_sum_ / fit_.count());
      stiffness_ = presses_ == 0 ? k : stiffness_ + (k - stiffness_) / (presses_ + 1.0);
      stiffest_ = std::fmax(stiffest_, k);
      if (presses_ < 15) ++presses_;
    }
    if (top_probe_) {
      dwelling_ = true;
      dwell_cycles_ = dwell_solved_ = 0;
      dwell_point_ = dwell_normal_ = Vec3::Zero();
      dwell_force_ = 0.0;
      Dwell(in, out);
      return;
    }
    Enter(State::kFollow, Reason::kForceReached, out);
    weak_s_ = 0.0;
    follow_s_ = 0.0;
    const Vec3 u = Horizontal(-in.tip_normal);
    if (!plane_started_) {
      plane_started_ = true;
      first_follow_ = in.tip;
      turned_ = 0.0;
      travel_since_record_ = config_.record_spacing;
      curvature_ = 0.0;
      force_loop_.Reset();
      bend_turn_ = 0.0;
      bend_travel_ = 0.0;
    }
    if (u.norm() > 1e-6) last_normal_ = u.normalized();
    last_tip_ = in.tip;
    return;
  }
  if ((in.tip - move_start_).dot(direction_) > max_travel_ + config_.max_press_travel) {
    BeginGuarded(State::kReacquire, direction_, config_.reacquire_travel, in.tip, out,
                 Reason::kContactLost);
  }
}

void Explorer::UpdateFollow(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  if (OffTip(in)) {
    DropPending();
    BeginBackOff(in.force, Vec3::Zero(), Outward(), in.force.norm(), out, Reason::kShaftContact);
    return;
  }
  if (Undercut(in, out)) return;
  if (!in.in_contact) {
    out.target = Vec3::Zero();
    if (++lost_cycles_ >= 2) LoseSurface(in, out);
    return;
  }
  lost_cycles_ = 0;
  follow_s_ += in.dt;
  if (follow_s_ > config_.jump_settle_s && ReadingJumped(in)) {
    // Before anything is recorded from the new reading. The presses' pooled stiffness
    // describes the old reading: the next press starts the pool again.
    ++reading_jumps_;
    presses_ = 0;
    LeaveAndRezero(in, out, Reason::kReadingJumped);
    return;
  }
  const bool solved = in.contact_status == Status::kOk;
  const double fn = solved ? in.normal_force : in.force.norm();
  weak_s_ = fn < config_.weak_contact_n ? weak_s_ + in.dt : 0.0;
  if (weak_s_ >= config_.weak_contact_s) {
    // The detector still reads a contact, so a re-acquire would take the drift for the
    // surface again: back off, re-zero, and search for the surface from there.
    LeaveAndRezero(in, out, Reason::kContactLost);
    return;
  }
  // Sliding onto a face that looks up: this plane runs over the object's top here.
  top_face_cycles_ = solved && fn >= config_.weak_contact_n &&
                             std::abs(in.tip_normal.z()) > config_.top_face_normal_z
                         ? top_face_cycles_ + 1
                         : 0;
  if (top_face_cycles_ >= 10) {
    planner_.MarkEmpty();
    PlanNext(out);
    out.reason = Reason::kNoObject;
    return;
  }
  // The normal from a faint force is its noise's direction: the follow keeps the last firm
  // one (explore_property --seed 1200, a stiff rounded box: 9.82 N when the follow turned
  // to the noise after a near loss of contact, 3.81 N with this).
  if (solved && fn >= config_.weak_contact_n) {
    const Vec3 u = Horizontal(-in.tip_normal);
    if (u.norm() > 1e-3) {
      const Vec3 un = u.normalized();
      const double turn = TurnBetween(last_normal_, un);
      turned_ += turn;
      last_normal_ = un;
      // Curvature over at least 2 mm of travel, so that the normal's noise averages out.
      bend_turn_ += turn;
      bend_travel_ += Horizontal(in.tip - last_tip_).norm();
      if (bend_travel_ >= 0.005) {
        curvature_ = std::abs(bend_turn_) / bend_travel_;
        bend_turn_ = 0.0;
        bend_travel_ = 0.0;
      }
    }
  }
  const double ds = Horizontal(in.tip - last_tip_).norm();
  travel_since_record_ += ds;
  last_tip_ = in.tip;

  // The force regulated along the normal (force_loop.h), the tangent speed slowed on tight
  // curves and while the force is far from its setpoint, and the plane's z held.
  const double vn = force_loop_.Update(fn, in.dt, stiffness_);
  const double error = force_loop_.error();
  double speed = config_.tangent_speed;
  const double bend = curvature_ * config_.curvature_radius_ref;
  if (bend > 1.0) speed /= bend;
  speed *= force_loop_.TangentShare();
  const Vec3 tangent = Vec3::UnitZ().cross(last_normal_);
  const double vz = ForceLoop::HeightSpeed(planner_.current_z(), in.commanded.z());
  out.target = speed * tangent + vn * last_normal_ + vz * Vec3::UnitZ();

  // Recorded once the force has stayed in its band for a while: a settling force tilts the
  // normal estimate (friction changing between stick and slip).
  const bool in_band = solved &&
                       std::abs(error) < config_.record_force_band * config_.force_setpoint_n &&
                       in.tip_normal.z() <= config_.undercut_normal_z;
  settled_cycles_ = in_band ? settled_cycles_ + 1 : 0;
  if (in_band && settled_cycles_ >= config_.record_settle_cycles &&
      travel_since_record_ >= config_.record_spacing) {
    Record(in, out);
    travel_since_record_ = 0.0;
  }
  const double home = Horizontal(in.tip - first_follow_).norm();
  if ((turned_ >= kTwoPi - 0.1 && home < config_.close_distance) || turned_ >= kTwoPi + 0.6) {
    // Round: brake, and close the plane and plan the next on the transit's first cycle, so
    // that the follow's work and the plane's are not one control step (the costliest on the
    // M7: docs/target.md).
    out.mode = MotionMode::kHold;
    out.target = Vec3::Zero();
    BeginTransit(After::kClosePlane, out, Reason::kPlaneClosed);
    transit_.Clear();
  }
}

void Explorer::ClosePlane(ExplorerOutputs& out) {
  out.mode = MotionMode::kHold;
  out.target = Vec3::Zero();
  if (planner_.Close() != Status::kOk) {
    GiveUpPlane(out, Reason::kPlaneGivenUp);
    return;
  }
  pending_.Flush();
  out.reason = Reason::kPlaneClosed;
  PlanNext(out);  // kTopFound when that was the last plane
  // Still the transit the plane closed into: only a new reason (the top found) is news.
  if (out.reason == Reason::kPlaneClosed) {
    out.transitioned = false;
    out.reason = Reason::kNone;
  }
}

bool Explorer::CountLoss(ExplorerOutputs& out) {
  if (++plane_losses_ <= config_.max_losses_per_plane) return false;
  GiveUpPlane(out, Reason::kPlaneGivenUp);
  return true;
}

void Explorer::LoseSurface(const ExplorerInputs& in, ExplorerOutputs& out) {
  if (CountLoss(out)) return;
  BeginGuarded(State::kReacquire, -last_normal_, config_.reacquire_travel, in.tip, out,
               Reason::kContactLost);
}

void Explorer::LeaveAndRezero(const ExplorerInputs& in, ExplorerOutputs& out, Reason reason) {
  if (CountLoss(out)) return;
  // Out along the last firm contact's normal (the follow keeps it under a faint force), not
  // along the faint reading: backing off along a drift drove the tip into a sphere (9.6 N),
  // and the plane's centre can be far off early in the first plane.
  BeginBackOff(Vec3::Zero(), Vec3::Zero(), last_normal_, in.force.norm(), out, reason);
  backoff_at_plane_ = true;
}

bool Explorer::ReadingJumped(const ExplorerInputs& in) {
  if (config_.jump_floor_n <= 0.0) return false;  // off
  const double threshold = config_.jump_floor_n + config_.jump_stiffness_margin * stiffness_ *
                                                      in.commanded_velocity.norm() *
                                                      in.force_step_s;
  const double fraction = in.force_step_n / threshold;
  largest_step_fraction_ = std::fmax(largest_step_fraction_, fraction);
  return fraction > 1.0;
}

bool Explorer::OffTip(const ExplorerInputs& in) {
  // The line of action misses the tip, or the wrench is not one tip contact (a shaft
  // contact fails the fit's residual gate).
  if (in.in_contact &&
      (in.contact_status == Status::kOffTip || in.contact_status == Status::kInconsistent)) {
    ++off_tip_cycles_;
  } else {
    off_tip_cycles_ = 0;
  }
  return off_tip_cycles_ >= 5;
}

void Explorer::Dwell(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kHold;
  out.target = Vec3::Zero();
  if (in.contact_status == Status::kOk) {
    dwell_point_ += in.contact_point;
    dwell_normal_ += in.tip_normal;
    dwell_force_ += in.normal_force;
    ++dwell_solved_;
  }
  if (++dwell_cycles_ < std::max(1, config_.top_dwell_cycles)) return;
  dwelling_ = false;
  if (dwell_solved_ > 0) {
    const double n = static_cast<double>(dwell_solved_);
    const Vec3 normal =
        dwell_normal_.norm() > 0.0 ? Vec3(dwell_normal_.normalized()) : -Vec3::UnitZ();
    RecordAt(dwell_point_ / n, normal, dwell_force_ / n, in.tip, out);
    ++top_contacts_;
  }
  NextTopPoint(out);
  out.reason = Reason::kTopContact;
}

void Explorer::Record(const ExplorerInputs& in, ExplorerOutputs& out) {
  RecordAt(in.contact_point, in.tip_normal, in.normal_force, in.tip, out);
}

void Explorer::RecordAt(const Vec3& contact_point, const Vec3& tip_normal, double normal_force,
                        const Vec3& tip_centre, ExplorerOutputs& out) {
  const double fn = std::fmax(0.0, normal_force);
  const double deformation = std::fmin(0.003, fn / stiffness_);
  ContactPoint c;
  c.point = contact_point - deformation * tip_normal;
  c.normal = -tip_normal;
  c.deformation = deformation;
  c.stiffness = stiffness_;
  c.normal_force = fn;
  c.plane = top_probe_ ? kTopPlane : static_cast<std::uint16_t>(planner_.count());
  c.measured_ns = now_ns_;
  c.point_sigma = point_sigma_;
  if (!top_probe_) planner_.AddContact(c.point, tip_centre);
  // Held back a few points (a top touch goes out at once: nothing of the shaft to wait for).
  if (pending_.Push(c, out.contact)) out.record = true;
  if (top_probe_) pending_.Flush();
}

void Explorer::BeginBackOff(const Vec3& away, const Vec3& pushing, const Vec3& fallback,
                            double force_n, ExplorerOutputs& out, Reason reason) {
  // A fresh back-off starts clean; one after an escape without a free path keeps what the
  // first one knew about the transit it came from.
  if (state_ != State::kBackOff && state_ != State::kEscape) {
    backoff_in_transit_ = false;
    backoff_at_plane_ = false;
  }
  backoff_.Begin(commanded_, away, pushing, fallback, force_n, state_ == State::kBackOff);
  backoff_reason_ = reason;
  // Capped near the object as a transit's leg.
  backoff_capped_ = Near(backoff_.Target()) || Near(commanded_);
  Enter(State::kBackOff, reason, out);
  PositionTarget(backoff_.Target(), backoff_capped_, out);
}

void Explorer::DropPending() { contacts_dropped_ += static_cast<std::uint32_t>(pending_.Drop()); }

bool Explorer::Undercut(const ExplorerInputs& in, ExplorerOutputs& out) {
  // Judged on a firm force only. As a press begins and as the slide starts, friction builds
  // up and tilts the reading (a bottle's vertical side read 6-7 degrees as the follow began,
  // and three planes of the explore table's bottles were left as out of reach): until the
  // follow has settled the tilt must last three times as long. Not judging until then let a
  // mug's shaft touch and record 6 points in the generated property runs; asking twice the
  // tilt until then, a vase's 7.
  const bool settled = state_ == State::kFollow && follow_s_ > config_.jump_settle_s;
  const int needed = settled ? config_.undercut_cycles : 3 * config_.undercut_cycles;
  const bool down = phase_ == Phase::kSides && !top_probe_ && in.in_contact &&
                    in.contact_status == Status::kOk &&
                    in.normal_force >= 0.5 * config_.force_setpoint_n &&
                    in.tip_normal.z() > config_.undercut_normal_z;
  undercut_cycles_ = down ? undercut_cycles_ + 1 : 0;
  if (undercut_cycles_ < needed) return false;
  undercut_cycles_ = 0;
  DropPending();
  // Out, away from the surface (the reading's direction is the surface's), never up into
  // what leans over the tip.
  const Vec3 away = Horizontal(-in.tip_normal);
  BeginBackOff(Vec3::Zero(), Vec3::Zero(), away.norm() > 1e-6 ? away : Outward(), in.force.norm(),
               out, Reason::kUndercut);
  return true;
}

void Explorer::StopTrapped(ExplorerOutputs& out) {
  trapped_ = true;
  Enter(State::kDone, Reason::kTrapped, out);
  out.mode = MotionMode::kHold;
}

void Explorer::BeginEscape(const ExplorerInputs& in, ExplorerOutputs& out, Reason reason) {
  // A back-off that meets the object again had the tool wedged (a tip between a handle and
  // its mug): what the follow still holds may have been measured with the shaft touching.
  DropPending();
  switch (escape_.Begin(commanded_, in.force.norm(), state_ == State::kEscape)) {
    case Escape::Start::kTrapped:
      StopTrapped(out);
      return;
    case Escape::Start::kNoPath:  // along the force
      BeginBackOff(in.force, Vec3::Zero(), Outward(), in.force.norm(), out, reason);
      return;
    case Escape::Start::kEscaping:
      break;
  }
  Enter(State::kEscape, reason, out);
  out.mode = MotionMode::kPosition;
  out.target = escape_.Target();
  out.speed_cap = config_.near_transit_speed;
}

void Explorer::UpdateEscape(const ExplorerInputs& in, ExplorerOutputs& out) {
  const Escape::Progress progress =
      escape_.Update(in.commanded, AtRest(in), in.in_contact, in.force.norm(), in.dt);
  out.mode = MotionMode::kPosition;
  out.target = escape_.Target();
  out.speed_cap = config_.near_transit_speed;
  if (progress == Escape::Progress::kBlocked) {
    BeginEscape(in, out, Reason::kUnexpectedContact);
    return;
  }
  if (progress == Escape::Progress::kMoving) return;
  // Out. The place it got stuck in is left, as after any back-off there.
  if (phase_ == Phase::kTop) {
    NextTopPoint(out);
    out.reason = Reason::kEscaped;
    return;
  }
  wide_rise_ = true;
  GiveUpPlane(out, Reason::kEscaped);
}

void Explorer::GiveUpPlane(ExplorerOutputs& out, Reason reason, bool counts) {
  if (counts) ++planes_given_up_;
  pending_.Flush();
  if (planner_.current_contacts() >= 3) {
    static_cast<void>(planner_.Close());
  } else if (counts) {
    planner_.MarkEmpty();
  }
  planner_.MarkTried();
  if (planes_given_up_ > 8 || unreachable_ > kMaxUnreachablePlanes) {
    StartTopProbe(out);
  } else {
    PlanNext(out);
  }
  out.reason = reason;
}

void Explorer::PlanNext(ExplorerOutputs& out) {
  plane_losses_ = 0;
  plane_s_ = 0.0;
  escape_.Succeeded();
  pending_.Flush();
  double z = 0.0;
  const NextPlane next = planner_.NextZ(z);
  if (next != NextPlane::kPlane) {
    StartTopProbe(out);
    return;
  }
  const Vec3 tip = commanded_;
  planner_.Begin(z);
  plane_started_ = false;
  top_probe_ = false;
  const bool have = planner_.count() > 0;
  plane_centroid_ = have ? planner_.Nearest(z).centroid : config_.centre_guess;
  const double r_out =
      have ? planner_.BracketTipRadius(z) + config_.clearance : config_.search_radius;
  const Eigen::Vector2d from = tip.head<2>() - plane_centroid_;
  // Out from the centroid towards the tip: its direction as a unit vector, not as an azimuth
  // through atan2, cos and sin (about 2,000 instructions of the M7's software libm on the step
  // that closes a plane, the costliest of a run: docs/target.md).
  const Eigen::Vector2d out_dir =
      from.norm() > 0.005 ? Eigen::Vector2d(from / from.norm()) : Dir(config_.start_azimuth);
  double r_here = std::fmax(r_out, from.norm());
  if (wide_rise_) r_here = std::fmax(r_here, config_.search_radius);
  wide_rise_ = false;
  transit_.Clear();
  AddWaypoint(At(plane_centroid_ + r_here * out_dir, tip.z()));
  AddWaypoint(At(plane_centroid_ + r_here * out_dir, z));
  AddWaypoint(At(plane_centroid_ + r_out * out_dir, z));
  BeginTransit(After::kRezeroThenSearch, out,
               out.reason == Reason::kNone ? Reason::kPlaneClosed : out.reason);
}

void Explorer::StartTopProbe(ExplorerOutputs& out) {
  phase_ = Phase::kTop;
  pending_.Flush();
  const Vec3 tip = commanded_;
  if (planner_.count() == 0) {
    transit_.Clear();
    AddWaypoint({tip.x(), tip.y(), config_.safe_z});
    BeginTransit(After::kFinish, out, Reason::kNoObject);
    return;
  }
  const PlaneSummary& top = planner_.plane(planner_.count() - 1);
  top_centre_ = top.centroid;
  top_ring_ = top.radius > 0.004 ? 0.5 * top.radius : 0.0;
  // Over the top: the tip's underside clear of the highest plane that touched or rode onto
  // the object (a plane that slid onto a face looking up did not sweep the centre clear).
  top_z_ = std::fmax(tip.z(), std::fmax(top.z, planner_.empty_z()) + config_.tip_radius) + 0.005;
  // Not below the table: in a ring's hole the probe would go down to it.
  top_floor_z_ = std::fmax(top.z - config_.tip_radius, config_.floor_z);
  top_index_ = -1;
  NextTopPoint(out);
  out.reason = Reason::kTopFound;
}

void Explorer::NextTopPoint(ExplorerOutputs& out) {
  const Vec3 tip = commanded_;
  top_probe_ = false;
  ++top_index_;
  const int n = top_ring_ > 0.0 ? config_.top_probe_points : 1;
  transit_.Clear();
  AddWaypoint({tip.x(), tip.y(), std::fmax(tip.z(), top_z_)});
  if (top_index_ >= n) {
    AddWaypoint({tip.x(), tip.y(), config_.safe_z});
    BeginTransit(After::kFinish, out, Reason::kTopContact);
    return;
  }
  Eigen::Vector2d xy = top_centre_;
  if (top_index_ > 0) xy += top_ring_ * Dir(kTwoPi * (top_index_ - 1) / (n - 1));
  AddWaypoint(At(xy, top_z_));
  BeginTransit(After::kTopProbe, out, Reason::kTopContact);
}

}  // namespace tactus::explore
