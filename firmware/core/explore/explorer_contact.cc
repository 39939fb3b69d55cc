// The explorer's contact states (explorer.h): the press, the dwell and the follow, the checks
// every contact state shares (a contact off the tip, an undercut) and the recording of their
// points. One class with explorer.cc, which runs the transits, re-zeros, searches and ways out.
#include "firmware/core/explore/explorer.h"

namespace tactus::explore {

void Explorer::BeginPress(const Vec3& direction, Event event, ExplorerOutputs& out) {
  // A top touch presses on a face that looks up; a side press that meets one is above the
  // sides.
  const bool top = state_ == State::kTopMove;
  press_.Begin(direction, commanded_, guarded_.start(),
               guarded_.travel() + config_.max_press_travel, !top);
  off_tip_.Reset();
  Fire(event, top ? State::kTopPress : State::kPress, out);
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
    mission_.NextTopPoint(Event::kTopMissed, *this, out);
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
      mission_.TopFace(*this, out);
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
  if (mission_.FollowBegins()) {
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
      mission_.NextTopPoint(Event::kTopMissed, *this, out);
      return;
    case Dwell::Progress::kDone:
      break;
  }
  if (dwell_.solved()) {
    RecordAt(dwell_.point(), dwell_.normal(), dwell_.force(), in.tip, out);
    ++top_contacts_;
  }
  mission_.NextTopPoint(Event::kTopContact, *this, out);
}

void Explorer::UpdateFollow(const ExplorerInputs& in, ExplorerOutputs& out) {
  out.mode = MotionMode::kVelocity;
  if (OffTip(in)) {
    DropPending();
    BeginBackOff(in.force, Vec3::Zero(), mission_.Outward(commanded_), in.force.norm(), out,
                 Event::kShaftContact);
    return;
  }
  if (Undercut(in, out)) return;
  if (lean().leaned()) {
    const Eigen::Vector2d centre = mission_.sweep().SearchCentre();
    lean().Track(in.tip, centre, in.wrist);
    follow_.SetPlaneLimits(lean().undercut_normal_z(),
                           lean().SpeedCap(in.tip, centre, in.turn_rate));
  }
  const Follow::Progress progress =
      follow_.Update(in, pool_.value(), mission_.sweep().planner().current_z());
  out.target = follow_.velocity();
  switch (progress) {
    case Follow::Progress::kFollowing:
      if (follow_.record()) Record(in, out);
      return;
    case Follow::Progress::kLost:
      mission_.Lost(in.tip, follow_.last_normal(), *this, out);
      return;
    case Follow::Progress::kReadingJumped:
      // The presses' pooled stiffness describes the old reading: the next press starts the
      // pool again.
      ++reading_jumps_;
      pool_.Restart();
      rise_pool_.Restart();
      mission_.Leave(follow_.last_normal(), in.force.norm(), Event::kReadingJumped, *this, out);
      return;
    case Follow::Progress::kFaint:
      // The detector still reads a contact, so a re-acquire would take the drift for the
      // surface again: back off, re-zero, and search for the surface from there.
      mission_.Leave(follow_.last_normal(), in.force.norm(), Event::kFaint, *this, out);
      return;
    case Follow::Progress::kTopFace:
      mission_.TopFace(*this, out);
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
                     top ? kTopPlane : static_cast<std::uint16_t>(planner().count()));
  if (!top) mission_.sweep().planner().AddContact(c.point, tip_centre);
  // A top touch goes out at once: nothing of the shaft to wait for.
  if (recorder_.Hold(c, top, out.contact)) out.record = true;
}

bool Explorer::Undercut(const ExplorerInputs& in, ExplorerOutputs& out) {
  // Judged on a firm force only, and with the tilt lasting longer until the follow has
  // settled (explore/contact_checks.h): the three explore-table bottle planes read as
  // undercuts as a press began without it; not judging at all until then let a mug's shaft
  // touch and record 6 points in the generated property runs, asking twice the tilt a vase's 7.
  const bool settled = state_ == State::kFollow && follow_.elapsed_s() > config_.jump_settle_s;
  const bool judged = mission_.phase() == Phase::kSides && !TopTouch() && in.in_contact &&
                      in.contact_status == Status::kOk &&
                      in.normal_force >= 0.5 * config_.force_setpoint_n;
  undercut_.Configure(config_.undercut_cycles, lean().undercut_normal_z());
  if (!undercut_.Update(judged, in.tip_normal.z(), settled)) return false;
  DropPending();
  // Out, away from the surface (the reading's direction is the surface's), never up into
  // what leans over the tip.
  const Vec3 away = Horizontal(-in.tip_normal);
  BeginBackOff(Vec3::Zero(), Vec3::Zero(), away.norm() > 1e-6 ? away : mission_.Outward(commanded_),
               in.force.norm(), out, Event::kUndercut);
  return true;
}

}  // namespace tactus::explore
