// The plane sweep as a mission over the skills (issue 23, item 3): today's exploration, the
// default and what the standalone firmware runs. Plane by plane up the object, each searched
// for, pressed on and followed round, then the top probed from above; a plane out of reach
// upright tried again leaning out when the configuration allows it.
//
// The explorer runs the skills and hands this class each event whose outcome is the sweep's
// to choose: a transit's arrival, a re-zero done, a search's end, a loss of the surface, a
// closed plane, a back-off or an escape done, a plane's time up. It chooses among the ways the
// transition table lists (the next plane, the top probe, the end), writes the transit's
// waypoints (Route) and begins the next skill (the methods explore/skill_port.h lists). It
// owns the sweep's bookkeeping (PlaneSweep), the ways (Route, with the wrist's plan) and the
// top probe's points (TopProbe). Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/explorer_config.h"
#include "firmware/core/explore/lean.h"
#include "firmware/core/explore/plane_sweep.h"
#include "firmware/core/explore/route.h"
#include "firmware/core/explore/skill_port.h"
#include "firmware/core/explore/top_probe.h"
#include "firmware/core/explore/transit.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

class SweepMission {
 public:
  // A leaned plane whose follow read this many cycles of undercut (a tip normal an upright
  // tool could not follow) is followed by a leaned plane.
  static constexpr int kLeanOnCycles = 20;
  // A search towards the plane's centre goes this far past it.
  static constexpr double kPastCentre = 0.002;  // m
  // A transit's leg whose rise is more than this share of its length is rising (HitFrom).
  static constexpr double kRisingShare = 0.7;

  // The sweep's, the route's and the top probe's shares of the configuration.
  Status Configure(const ExplorerConfig& config);
  // A run begins from `tip`: the first approach.
  template <class Skills>
  void Start(const Vec3& tip, Skills& skills, ExplorerOutputs& out);

  // A transit at its last waypoint (kTransit, kTopTransit or kRetract).
  template <class Skills>
  void Arrived(Skills& skills, ExplorerOutputs& out);
  // A re-zero done: the search of the plane, or the top touch's move down.
  template <class Skills>
  void Rezeroed(const Vec3& tip, Skills& skills, ExplorerOutputs& out);
  // A guarded move's travel used up without a contact (`state`: which move).
  template <class Skills>
  void MaxTravel(const Vec3& tip, Skills& skills, ExplorerOutputs& out);
  // A face that looks up where a side was searched for: the plane is empty.
  template <class Skills>
  void TopFace(Skills& skills, ExplorerOutputs& out);
  // A press reached the setpoint on the sides: true when it is the plane's first follow.
  bool FollowBegins();
  // The follow lost the surface (`last_normal`: its last firm one): re-acquire, or give the
  // plane up after too many losses.
  template <class Skills>
  void Lost(const Vec3& tip, const Vec3& last_normal, Skills& skills, ExplorerOutputs& out);
  // The follow cannot trust its reading (`cause`: faint or jumped): back off along the last
  // firm normal, then re-zero and search from there; or give the plane up.
  template <class Skills>
  void Leave(const Vec3& last_normal, double force_n, Event cause, Skills& skills,
             ExplorerOutputs& out);
  // The cycle after a follow went round: the plane closes (`leaning_cycles`: how long the
  // follow read an undercut), the next is planned.
  template <class Skills>
  void Close(int leaning_cycles, Skills& skills, ExplorerOutputs& out);
  // A transit met the object (`force`: world, on the tip): what a back-off from here backs off
  // from, when not the plane. In the top phase, a transit that met it rising, pushed down (an
  // overhang over the last plane, not the top it has just touched), makes the next rise a
  // wide one.
  bool HitFrom(const Vec3& commanded, const Transit& transit, State state, const Vec3& force,
               PlaneSweep::BackedOffFrom& from);
  // A back-off ended clear; `from` and `cause` are what it backed off from and why.
  template <class Skills>
  void BackedOff(PlaneSweep::BackedOffFrom from, Event cause, Skills& skills, ExplorerOutputs& out);
  // An escape got out: the place it got stuck in is left.
  template <class Skills>
  void Escaped(Skills& skills, ExplorerOutputs& out);
  // For `event`: the plane given up (`counts`: towards the give-up limit, and an empty plane,
  // not one out of reach), then the next plane or the top probe.
  template <class Skills>
  void GiveUp(Event event, Skills& skills, ExplorerOutputs& out, bool counts = true);
  // The next top point, or the end when none is left.
  template <class Skills>
  void NextTopPoint(Event event, Skills& skills, ExplorerOutputs& out);

  Phase phase() const { return phase_; }
  // Where moves run capped, round the plane's centre; horizontal out from it to `tip`.
  NearZone Zone() const { return {sweep_.centre(), search_radius_, safe_z_}; }
  Vec3 Outward(const Vec3& tip) const { return sweep_.Outward(tip); }
  // The next rise's way out (a default WideRise: none), as rise_wide_ said; asked once.
  WideRise TakeRise();
  PlaneSweep& sweep() { return sweep_; }
  const PlaneSweep& sweep() const { return sweep_; }
  Route& route() { return route_; }
  Lean& lean() { return route_.lean(); }
  const Lean& lean() const { return route_.lean(); }

 private:
  // For `event`: the next plane, or the top probe when the sides are done.
  template <class Skills>
  void PlanNext(Event event, Skills& skills, ExplorerOutputs& out);
  template <class Skills>
  void StartTopProbe(Event event, Skills& skills, ExplorerOutputs& out);

  PlaneSweep sweep_;
  Route route_;
  TopProbe top_probe_;
  Phase phase_ = Phase::kSides;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();  // the first approach's point
  // Out to the search radius round the centre guess (the envelope's: nothing stands above it)
  // before the next rise of the top probe or the way up: after a rise where the tool stood
  // ran into the object (an overhang over the last plane). None: WideRise{}.
  bool rise_wide_ = false;
  double first_z_ = 0.0;
  double search_radius_ = 0.0;
  double safe_z_ = 0.0;
  double reacquire_travel_ = 0.0;
};

// The mission's choices, on the skills `Skills` (the explorer, or a test's fake: the methods
// skill_port.h lists). A template rather than a virtual interface, so that every call is
// direct: the M7's worst-case stack bound (tests/target/stack-bound) admits no indirect call.

template <class Skills>
void SweepMission::Start(const Vec3& tip, Skills& skills, ExplorerOutputs& out) {
  sweep_.Start();
  route_.Reset();
  phase_ = Phase::kSides;
  rise_wide_ = false;
  route_.FirstApproach(tip, start_, first_z_, Zone(), skills.transit());
  skills.BeginTransit(State::kTransit, Event::kStart, out);
}

template <class Skills>
void SweepMission::Arrived(Skills& skills, ExplorerOutputs& out) {
  switch (skills.state()) {
    case State::kTransit:
      sweep_.Arrived();
      skills.BeginRezero(State::kRezero, Event::kArrived, out);
      return;
    case State::kTopTransit:
      // Re-zeroed before each touch: an axial contact's position rests on the torque alone,
      // and the torque drifts (about 1.2 mN*m per minute).
      skills.BeginRezero(State::kTopRezero, Event::kArrived, out);
      return;
    default:
      skills.Go(Event::kArrived, State::kDone, out);
      return;
  }
}

template <class Skills>
void SweepMission::Rezeroed(const Vec3& tip, Skills& skills, ExplorerOutputs& out) {
  if (skills.state() == State::kTopRezero) {
    skills.BeginGuarded(State::kTopMove, -Vec3::UnitZ(), top_probe_.travel(), tip, Event::kRezeroed,
                        out);
    return;
  }
  const Eigen::Vector2d to = sweep_.centre() - tip.head<2>();
  skills.BeginGuarded(State::kGuardedMove, At(to, 0.0), to.norm() + kPastCentre, tip,
                      Event::kRezeroed, out);
}

template <class Skills>
void SweepMission::MaxTravel(const Vec3& tip, Skills& skills, ExplorerOutputs& out) {
  const State state = skills.state();
  if (state == State::kTopMove) {
    NextTopPoint(Event::kTopMissed, skills, out);
    return;
  }
  if (state == State::kReacquire) {
    const Eigen::Vector2d to = sweep_.SearchCentre() - tip.head<2>();
    skills.BeginGuarded(State::kSearch, At(to, 0.0), to.norm() + kPastCentre, tip,
                        Event::kMaxTravel, out);
    return;
  }
  if (state == State::kSearch || sweep_.planner().current_contacts() > 0) {
    GiveUp(Event::kMaxTravel, skills, out);
    return;
  }
  sweep_.planner().MarkEmpty();
  PlanNext(Event::kPlaneEmpty, skills, out);
}

template <class Skills>
void SweepMission::TopFace(Skills& skills, ExplorerOutputs& out) {
  // Touching a face that looks up (or down), not a side: this z is above the object's sides
  // here. The plane counts as empty; the top is probed from above. A press's first such faces
  // before any plane closed only move the next plane up (PlanePlanner::MarkFace).
  if (skills.state() == State::kPress) {
    sweep_.planner().MarkFace();
  } else {
    sweep_.planner().MarkEmpty();
  }
  PlanNext(Event::kTopFace, skills, out);
}

template <class Skills>
void SweepMission::Lost(const Vec3& tip, const Vec3& last_normal, Skills& skills,
                        ExplorerOutputs& out) {
  if (sweep_.CountLoss()) {
    GiveUp(Event::kPlaneGivenUp, skills, out);
    return;
  }
  skills.BeginGuarded(State::kReacquire, -last_normal, reacquire_travel_, tip, Event::kContactLost,
                      out);
}

template <class Skills>
void SweepMission::Leave(const Vec3& last_normal, double force_n, Event cause, Skills& skills,
                         ExplorerOutputs& out) {
  if (sweep_.CountLoss()) {
    GiveUp(Event::kPlaneGivenUp, skills, out);
    return;
  }
  // Out along the last firm contact's normal (the follow keeps it under a faint force), not
  // along the faint reading: backing off along a drift drove the tip into a sphere (9.6 N),
  // and the plane's centre can be far off early in the first plane.
  skills.BeginBackOff(last_normal, force_n, cause, PlaneSweep::BackedOffFrom::kSearchHere, out);
}

template <class Skills>
void SweepMission::Close(int leaning_cycles, Skills& skills, ExplorerOutputs& out) {
  if (sweep_.planner().Close() != Status::kOk) {
    GiveUp(Event::kPlaneGivenUp, skills, out);
    return;
  }
  skills.Flush();
  if (lean().leaned() && leaning_cycles >= kLeanOnCycles) sweep_.LeanNext();
  PlanNext(Event::kPlanned, skills, out);
}

template <class Skills>
void SweepMission::BackedOff(PlaneSweep::BackedOffFrom from, Event cause, Skills& skills,
                             ExplorerOutputs& out) {
  if (phase_ == Phase::kTop) {
    NextTopPoint(Event::kBackedOff, skills, out);
    return;
  }
  const bool out_of_reach = cause == Event::kShaftContact || cause == Event::kUndercut;
  switch (sweep_.BackedOff(from, out_of_reach)) {
    case PlaneSweep::AfterBackOff::kSearchHere:
      skills.BeginRezero(State::kRezero, Event::kBackedOff, out);
      return;
    case PlaneSweep::AfterBackOff::kReplan:
      PlanNext(Event::kBackedOff, skills, out);
      return;
    case PlaneSweep::AfterBackOff::kUnreachable:
      GiveUp(Event::kBackedOff, skills, out, false);
      return;
    case PlaneSweep::AfterBackOff::kGiveUp:
      GiveUp(Event::kBackedOff, skills, out);
      return;
    case PlaneSweep::AfterBackOff::kLeanOut:
      route_.ToLeanedPlane(skills.commanded(), sweep_, skills.wrist(), Zone(), skills.transit());
      skills.BeginTransit(State::kTransit, Event::kLeanOut, out);
      return;
  }
}

template <class Skills>
void SweepMission::Escaped(Skills& skills, ExplorerOutputs& out) {
  if (phase_ == Phase::kTop) {
    NextTopPoint(Event::kEscaped, skills, out);
    return;
  }
  sweep_.RiseWide();
  GiveUp(Event::kEscaped, skills, out);
}

template <class Skills>
void SweepMission::GiveUp(Event event, Skills& skills, ExplorerOutputs& out, bool counts) {
  skills.Flush();
  if (sweep_.GiveUp(counts)) {
    StartTopProbe(event, skills, out);
  } else {
    PlanNext(event, skills, out);
  }
}

template <class Skills>
void SweepMission::PlanNext(Event event, Skills& skills, ExplorerOutputs& out) {
  skills.Planned();
  skills.Flush();
  const Eigen::Vector2d centre_before = sweep_.centre();
  if (!sweep_.NextPlane()) {
    StartTopProbe(event, skills, out);
    return;
  }
  route_.ToPlane(skills.commanded(), centre_before, sweep_, skills.wrist(), Zone(),
                 skills.transit());
  skills.BeginTransit(State::kTransit, event, out);
}

template <class Skills>
void SweepMission::StartTopProbe(Event event, Skills& skills, ExplorerOutputs& out) {
  phase_ = Phase::kTop;
  skills.Flush();
  const PlanePlanner& planner = sweep_.planner();
  if (planner.count() == 0) {
    route_.Up(skills.commanded(), sweep_.centre(), Zone(), skills.transit(), TakeRise());
    skills.BeginTransit(State::kRetract, event, out);
    return;
  }
  top_probe_.Begin(planner.plane(planner.count() - 1), planner.empty_z(), skills.commanded().z());
  NextTopPoint(event, skills, out);
}

template <class Skills>
void SweepMission::NextTopPoint(Event event, Skills& skills, ExplorerOutputs& out) {
  const bool more = route_.ToTopPoint(skills.commanded(), sweep_.centre(), top_probe_, Zone(),
                                      skills.transit(), TakeRise());
  skills.BeginTransit(more ? State::kTopTransit : State::kRetract, event, out);
}

}  // namespace tactus::explore
