// The exploration state machine: the paper's Fig. 6, grown up (docs/explore.md).
//
//   approach -> rezero -> guarded move --contact--> press --force reached--> follow
//   follow: tangent velocity in the z-plane, normal force regulated, a contact recorded
//           every `record_spacing` of travel; the normal turning a full circle with the tip
//           back near the plane's first contact closes the plane
//   contact lost -> reacquire (back along the last normal) -> new search direction
//           (towards the plane's centroid) -> the plane is given up
//   plane closed -> close_plane -> transit to the next plane's z (PlanePlanner) -> rezero ->
//           guarded move
//   a plane with no object -> (top found) -> top probe (explore/top_probe.h): for each point
//           over the last contour, top_transit -> top_rezero -> top_move (down) -> top_press
//           -> dwell (the mean of the held solutions); then retract -> done
//   a contact off the tip (the shaft) -> back off along the force, give up the plane
//   a contact where none is expected (moving between planes) -> back off, re-plan
//
// It runs once per arm cycle, in Cartesian space (the tip centre, world frame), and asks for
// motion as a position or velocity target for the trajectory generator, with the tool's tilt
// (ExplorerOutputs::tilt: upright, unless a plane out of reach upright is followed leaning out,
// ExplorerConfig::undercut_lean and explore/lean.h).
//
// Three parts (issue 23). The skills (transit, re-zero, guarded move, press, follow, dwell,
// back-off, escape) are classes of their own that report their progress. This class runs the
// state's skill each update, turns its progress and the contact checks (a wrench off the tip,
// an undercut) into events, and fires each transition from the table (explore/transitions.h),
// which gives its reason. Where what comes next is the mission's choice, it hands the event to
// the plane sweep (explore/sweep_mission.h), which chooses and begins the next skill through
// the methods explore/skill_port.h lists.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/contact_checks.h"
#include "firmware/core/explore/contact_point.h"
#include "firmware/core/explore/contact_recorder.h"
#include "firmware/core/explore/dwell.h"
#include "firmware/core/explore/explorer_config.h"
#include "firmware/core/explore/follow.h"
#include "firmware/core/explore/guarded_move.h"
#include "firmware/core/explore/press.h"
#include "firmware/core/explore/recovery.h"
#include "firmware/core/explore/rezero.h"
#include "firmware/core/explore/skill_port.h"
#include "firmware/core/explore/sweep_mission.h"
#include "firmware/core/explore/transit.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

// The skill runner under a mission (the plane sweep, explore/sweep_mission.h): it runs the
// state's skill each update and fires the transitions; the mission chooses what comes next
// through the methods explore/skill_port.h lists.
class Explorer {
 public:
  static constexpr std::uint16_t kTopPlane = 0xFFFF;
  // A press's rise (Press::rise_stiffness) reads at most this many times the contact's true
  // stiffness (0.9-1.6 on the property runs' objects).
  static constexpr double kRiseOverTruth = 1.6;

  Status Configure(const ExplorerConfig& config);
  // Begins from the current tip position.
  void Start(const Vec3& tip);
  void Stop();
  ExplorerOutputs Update(const ExplorerInputs& in);

  State state() const { return state_; }
  Phase phase() const { return mission_.phase(); }
  // Whether this state reads the contact solver's point and normal (the controller solves
  // only then: a transit, a back-off or a search uses the force alone).
  bool WantsContact() const {
    return state_ == State::kPress || state_ == State::kFollow || state_ == State::kTopPress ||
           state_ == State::kDwell;
  }
  // Finished, and every recorded contact out.
  bool done() const { return state_ == State::kDone && recorder_.held() == 0; }
  // Stopped because every escape ran into something (the controller latches a safe stop).
  bool trapped() const { return trapped_; }
  // Since Start: events the transition table (explore/transitions.h) does not list for the
  // state they happened in. Each stops the run as trapped; any is a defect.
  std::uint32_t unlisted() const { return unlisted_; }
  // Since Start: planes left as unreachable from here (shaft contacts, undercuts), recorded
  // contacts dropped as possibly the shaft's, escapes along the free path.
  std::uint16_t unreachable() const { return mission_.sweep().unreachable(); }
  std::uint32_t contacts_dropped() const { return recorder_.dropped(); }
  std::uint32_t escapes() const { return recovery_.escapes(); }
  const PlanePlanner& planner() const { return mission_.sweep().planner(); }
  std::uint16_t planes_closed() const { return static_cast<std::uint16_t>(planner().count()); }
  std::uint16_t planes_given_up() const { return mission_.sweep().given_up(); }
  std::uint16_t top_contacts() const { return top_contacts_; }
  double stiffness() const { return pool_.value(); }
  // The stiffness the recorded points' deformation is taken out with: the presses' pooled
  // fit; before any press has fitted one, the pooled rise of the presses too short to fit
  // (stiff contacts: Press::rise_stiffness); before either, the prior. The force loop never
  // plans with the rise (too noisy to regulate on); the guard takes a bound from it.
  double DeformationStiffness() const {
    if (pool_.presses() > 0 || rise_pool_.presses() == 0) return pool_.value();
    return rise_pool_.value();
  }
  // The stiffest single press since Start (N/m; 0 before the first).
  double stiffest() const { return pool_.stiffest(); }
  // The presses' pooled stiffness, or 0 before the first press (or after a reading jump
  // restarted the pool): the force guard plans its stops with it. Never below what the
  // presses too short to fit say the truth is at least (their rise reads at most
  // kRiseOverTruth times it): a fit can read low where the tip slides off a thin or curved
  // part as it presses (a mug's handle, pressed obliquely by a leaned tool: 1,979 N/m fitted
  // against 5,530, its rises 7,600-11,600), and the guard must not stop on less than the truth.
  double stiffness_measured() const {
    if (pool_.presses() == 0) return 0.0;
    if (rise_pool_.presses() == 0) return pool_.value();
    return std::fmax(pool_.value(), rise_pool_.value() / kRiseOverTruth);
  }
  // Since Start: follows left on a jump of the force reading (jump_floor_n), and the
  // largest one-sample step a follow saw as a fraction of its threshold (above 1 leaves).
  std::uint32_t reading_jumps() const { return reading_jumps_; }
  double largest_step_fraction() const { return follow_.largest_step_fraction(); }
  // Since Start, the object has met the tool off its tip (a shaft contact), and the tool now
  // moves into space nothing has touched yet: the tip and the shaft may meet it together
  // (ForceGuard::kTipAndShaft).
  bool TipAndShaftMayMeet() const { return shaft_met_ && MovesIntoUnknown(state_); }

 private:
  // What the mission asks of the skills (explore/skill_port.h).
  friend class SweepMission;
  const Vec3& commanded() const { return commanded_; }
  const Wrist& wrist() const { return wrist_; }
  Transit& transit() { return transit_; }
  void Go(Event event, State to, ExplorerOutputs& out) { Fire(event, to, out); }
  void BeginTransit(State to, Event event, ExplorerOutputs& out);
  void BeginRezero(State s, Event event, ExplorerOutputs& out);
  void BeginGuarded(State s, const Vec3& direction, double travel, const Vec3& from, Event event,
                    ExplorerOutputs& out);
  void BeginBackOff(const Vec3& direction, double force_n, Event cause,
                    PlaneSweep::BackedOffFrom from, ExplorerOutputs& out);
  void Planned();
  void Flush();

  // The one place a transition happens: `event` in the state now, going to `to`; the
  // transition table gives its reason (explore/transitions.h).
  void Fire(Event event, State to, ExplorerOutputs& out);
  bool InTransit() const {
    return state_ == State::kTransit || state_ == State::kTopTransit || state_ == State::kRetract ||
           state_ == State::kClosePlane;
  }
  // A top touch's move down, press or dwell.
  bool TopTouch() const {
    return state_ == State::kTopMove || state_ == State::kTopPress || state_ == State::kDwell;
  }
  Lean& lean() { return mission_.lean(); }
  // The generator's pose this update, with the lean's azimuth (the path an escape retraces).
  Waypoint Pose(const ExplorerInputs& in) const {
    return {in.commanded, in.commanded_tilt, mission_.lean().azimuth()};
  }
  // A position move to `target`, at near_transit_speed when `capped`.
  void PositionTarget(const Vec3& target, bool capped, ExplorerOutputs& out) const;
  void BeginPress(const Vec3& direction, Event event, ExplorerOutputs& out);
  // Backs off (Recovery::BeginBackOff: along `away`, `fallback` or against `pushing`).
  // `force_n`: the force on the tip now.
  void BeginBackOff(const Vec3& away, const Vec3& pushing, const Vec3& fallback, double force_n,
                    ExplorerOutputs& out, Event cause);
  void Record(const ExplorerInputs& in, ExplorerOutputs& out);
  void RecordAt(const Vec3& contact_point, const Vec3& tip_normal, double normal_force,
                const Vec3& tip_centre, ExplorerOutputs& out);
  bool OffTip(const ExplorerInputs& in);
  // A side contact on an undercut (the surface faces down): true, and the plane is being left.
  bool Undercut(const ExplorerInputs& in, ExplorerOutputs& out);
  // The held contacts were possibly the shaft's: dropped.
  void DropPending();
  // Every way out it knows ran into something: stop and hold, never push harder.
  void StopTrapped(ExplorerOutputs& out);
  // Leaves along the free path, or, without one, backs off along the force
  // (Recovery::BeginEscape).
  void BeginEscape(const ExplorerInputs& in, ExplorerOutputs& out, Event cause);
  void UpdateEscape(const ExplorerInputs& in, ExplorerOutputs& out);
  // Enters the state a recovery step names and does what its end leads to.
  void Apply(Recovery::Step step, ExplorerOutputs& out);

  void UpdateState(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateTransit(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateRezero(const ExplorerInputs& in, ExplorerOutputs& out);
  // A transit met the object (or arrived still touching it where a re-zero comes next): back
  // off and re-plan, escape past Transit::kMaxHits, stop trapped past twice as many.
  void TransitHit(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateGuarded(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdatePress(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateDwell(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateFollow(const ExplorerInputs& in, ExplorerOutputs& out);

  ExplorerConfig config_;
  // What comes next: the plane sweep, its ways and its top probe.
  SweepMission mission_;
  Press press_;
  Dwell dwell_;
  Follow follow_;
  StiffnessPool pool_;
  StiffnessPool rise_pool_;  // the presses too short to fit (Press::rise_stiffness)
  State state_ = State::kIdle;
  Transit transit_;
  GuardedMove guarded_;  // of a guarded move, a re-acquire, a search or a top move
  Rezero rezero_;
  OffTipCheck off_tip_;
  Vec3 commanded_ = Vec3::Zero();  // the generator's position at this update
  Wrist wrist_;                    // and the wrist's joints
  std::uint32_t reading_jumps_ = 0;
  bool shaft_met_ = false;
  // The contacts held back; the back-off and the escape along the free path.
  ContactRecorder recorder_;
  Recovery recovery_;
  UndercutCheck undercut_;
  bool trapped_ = false;
  std::uint32_t unlisted_ = 0;
  std::uint16_t top_contacts_ = 0;
};

}  // namespace tactus::explore
