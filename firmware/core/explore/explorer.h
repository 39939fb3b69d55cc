// The exploration state machine: the paper's Fig. 6, grown up (docs/explore.md).
//
//   approach -> rezero -> guarded move --contact--> press --force reached--> follow
//   follow: tangent velocity in the z-plane, normal force regulated, a contact recorded
//           every `record_spacing` of travel; the normal turning a full circle with the tip
//           back near the plane's first contact closes the plane
//   contact lost -> reacquire (back along the last normal) -> new search direction
//           (towards the plane's centroid) -> the plane is given up
//   plane closed -> retract -> next plane's z (PlanePlanner) -> rezero -> guarded move
//   a plane with no object -> (top found) -> top probe: downward guarded moves over the last
//           contour -> done
//   a contact off the tip (the shaft) -> back off along the force, give up the plane
//   a contact where none is expected (moving between planes) -> back off, re-plan
//
// It runs once per arm cycle, in Cartesian space (the tip centre, world frame, orientation
// held by the controller), and asks for motion as a position or velocity target for the
// trajectory generator. Every transition carries its reason.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/back_off.h"
#include "firmware/core/explore/contact_point.h"
#include "firmware/core/explore/escape.h"
#include "firmware/core/explore/force_loop.h"
#include "firmware/core/explore/pending_contacts.h"
#include "firmware/core/explore/plane_planner.h"
#include "firmware/core/explore/stiffness_fit.h"
#include "firmware/core/explore/transit.h"

namespace tactus::explore {

enum class State : std::uint8_t {
  kIdle,
  kTransit,      // a position move through waypoints (approach, retract, next plane, top)
  kRezero,       // holding still while the F/T bias is re-zeroed
  kGuardedMove,  // searching along a direction until contact or max travel
  kPress,        // pressing on to the force setpoint, measuring the local stiffness
  kFollow,       // tangent following with force regulation
  kReacquire,    // contact lost: back along the last normal
  kSearch,       // another search direction: towards the plane's centroid
  kBackOff,      // away from an off-tip or unexpected contact
  kEscape,       // a back-off ran into something: back along the free path it came by
  kDone,
};

enum class Reason : std::uint8_t {
  kNone,
  kStarted,
  kArrived,
  kRezeroed,
  kContact,
  kMaxTravel,
  kForceReached,
  kContactLost,
  kReacquired,
  kPlaneClosed,
  kPlaneGivenUp,
  kNoObject,
  kTopFound,
  kTopContact,
  kTopMissed,
  kShaftContact,
  kUnexpectedContact,
  kBackedOff,
  kStopped,
  kFinished,
  kReadingJumped,  // the force reading changed faster than the contact can (a sensor fault)
  kUndercut,       // the surface faces down here: the shaft may touch what is above it
  kEscaped,        // back out along the free path; the place is left
  kTrapped,        // every escape ran into something: stopped, never pushing harder
};

const char* StateName(State s);
const char* ReasonName(Reason r);

enum class Phase : std::uint8_t { kSides, kTop };

struct ExplorerConfig {
  PlannerConfig planes;
  Eigen::Vector2d centre_guess{0.45, 0.0};  // m, world: where the object is expected
  double search_radius = 0.090;             // m, first approach this far from the centre guess
  double start_azimuth = 3.14159265358979323846;  // rad, of the first approach point
  double safe_z = 0.30;                           // m, tip centre height for moves over the object
  double tip_radius = 0.010;                      // m (the controller fills it from the tool)
  double guarded_speed = 0.015;                   // m/s
  // Transits that end near the object (within search_radius of its centre, below safe_z),
  // or leave it for anywhere below safe_z, go no faster than this: moving into space the
  // planes have not swept, an unexpected contact must stop within the force limit (at
  // 8,000 N/m the brake from 25 mm/s adds about 0.4 mm; docs/explore.md).
  double near_transit_speed = 0.025;  // m/s
  // Re-plans of a plane after an unexpected contact on the way to it (then it is given up).
  int max_transit_replans = 2;
  double press_speed = 0.003;  // m/s
  double force_setpoint_n = 1.5;
  double force_gain = 0.004;          // m/s per N of force error (admittance)
  double force_integral_gain = 0.02;  // m/s per N*s
  // The force loop's gain is the admittance times the contact's stiffness: on contacts
  // stiffer than this (as the presses measure them) both gains scale down by the ratio,
  // which keeps the loop's gain at most that of this stiffness.
  double gain_reference_stiffness = 4000.0;  // N/m
  double tangent_speed = 0.035;              // m/s on gentle curves
  double curvature_radius_ref = 0.025;       // m: tighter tip paths slow down in proportion
  double record_spacing = 0.002;             // m of tip travel between recorded contacts
  // Contacts are recorded only while the force is regulated: within this fraction of the
  // setpoint (a transient tilts the tip's normal estimate).
  double record_force_band = 0.3;
  int record_settle_cycles = 0;       // arm cycles in the band before recording (docs/explore.md)
  double clearance = 0.008;           // m outside the contour when moving between planes
  double reacquire_travel = 0.006;    // m
  double backoff_distance = 0.010;    // m
  double max_press_travel = 0.006;    // m
  double close_distance = 0.004;      // m from the plane's first follow point
  double default_stiffness = 2000.0;  // N/m, until a press measures one
  // A plane whose follow loses the surface more often than this is given up (a rounded
  // corner on a slippery object kept one plane going for 880 s in the property runs).
  int max_losses_per_plane = 200;
  // A plane still being searched or followed after this long is given up (s of robot
  // time on the plane; the bottle's 22 planes take 207 s, transits included).
  double max_plane_s = 120.0;
  // A follow whose force stays under weak_contact_n for weak_contact_s has lost the
  // surface, whatever the detector says: the bias drifts past the detector's off threshold
  // on a long plane, and following that drift ran the tip off the object at the follow's
  // slowest speed until the workspace limit tripped (2 of 200 property runs). It backs
  // off, re-zeroes and searches again from there.
  double weak_contact_n = 0.3;
  double weak_contact_s = 2.0;
  // A follow whose force reading along the contact normal changes in one sample by more
  // than
  //   jump_floor_n + jump_stiffness_margin * stiffness * |commanded velocity| * gap
  // (gap: the time between the samples) changes faster than the contact can: a static
  // object's normal force moves with the tip, at most the stiffness times the tip's travel
  // (friction's part does not: a stuck contact's tangential stiffness is far higher). The
  // sensor has changed (a scale or bias step), and the stiffness the last press measured no
  // longer fits the reading, so the contacts' deformation would be wrong: it backs off,
  // re-zeroes and searches again, and the next press measures the stiffness anew. The floor
  // is 7 sigma of the Mini45's one-sample Fz difference (0.05 N each; a side contact's
  // normal lies along Fx and Fy, at 0.02 N). 0 turns it off.
  double jump_floor_n = 0.5;
  double jump_stiffness_margin = 2.0;
  // Not in a follow's first jump_settle_s: as the slide begins, friction builds up from the
  // press's zero within a few samples, and on stiff (over 4,900 N/m), rough (over 0.3)
  // bottles in the property runs that read as jumps 28-59 ms into the follow.
  double jump_settle_s = 0.1;
  // Time constant of the wrench filter ahead of the explorer (the controller sets it from
  // the conditioner's low-pass), s.
  double force_filter_time_constant_s = 0.0;
  // A side press whose contact normal has |z| above this is on a top face: the plane is
  // above the object's sides there.
  double top_face_normal_z = 0.85;
  int top_probe_points = 5;  // centre plus a ring (at half the last contour's radius)
  // A top touch holds at the force setpoint this many arm cycles (0.21 s) and records the
  // mean of their solutions: its contact is near the tool axis, where the point's lateral
  // position rests on the force's noise times the 110 mm lever (about 0.35 mm per filtered
  // sample at 1.5 N).
  int top_dwell_cycles = 60;
  // The lowest the tip centre goes (the table plus the tip radius and a millimetre; the
  // controller sets it to the force guard's floor).
  double floor_z = 0.011;
  // A side contact whose tip normal points up more than this (the surface faces down by
  // more than about 6 degrees) for undercut_cycles arm cycles is an undercut: a vertical
  // shaft above the tip meets a surface that leans over it (a wall leaning out by theta
  // reaches the 4 mm shaft (R - r cos theta) / sin theta above the tip centre: 60 mm at 6
  // degrees; the property runs' cups, eggs, vases and rings touched it at normals 9-37 degrees
  // down). Not recorded; the plane is left as out of reach from here.
  double undercut_normal_z = 0.10;
  int undercut_cycles = 10;
  // Recorded contacts go out this many points later (explore/pending_contacts.h); those
  // still held when the plane is left for a shaft contact or an undercut are dropped.
  int pending_points = 5;
  // A back-off that runs into something retraces the free path (explore/path_memory.h)
  // this far; an escape that runs into something again starts another, and after
  // max_escapes the explorer stops (Reason::kTrapped) rather than push.
  double escape_distance = 0.020;  // m
  int max_escapes = 3;
  double path_spacing = 0.002;  // m between the free path's points
  Status Validate() const;
};

struct ExplorerInputs {
  double dt = 0.0035;                      // s since the last update (the arm cycle)
  std::uint64_t now_ns = 0;                // the controller's clock (recorded contacts carry it)
  Vec3 tip = Vec3::Zero();                 // measured tip centre, world
  Vec3 commanded = Vec3::Zero();           // the generator's position, world
  Vec3 commanded_velocity = Vec3::Zero();  // world
  bool in_contact = false;                 // the contact detector
  bool rezeroing = false;                  // the conditioner is still re-zeroing
  Vec3 force = Vec3::Zero();               // conditioned force on the tip, world
  // The contact solver's result this cycle (valid when in_contact), world frame.
  Status contact_status = Status::kForceTooSmall;
  Vec3 contact_point = Vec3::Zero();  // on the tip sphere
  Vec3 tip_normal = Vec3::Zero();     // the tip's outward normal at the contact
  double normal_force = 0.0;          // N
  double point_sigma = 0.0;           // m, the solver's
  // The largest one-sample change of the force reading along the contact normal since
  // the last update, N, and the longest time between those samples, s.
  double force_step_n = 0.0;
  double force_step_s = 0.001;
};

enum class MotionMode : std::uint8_t { kHold, kPosition, kVelocity };

struct ExplorerOutputs {
  MotionMode mode = MotionMode::kHold;
  Vec3 target = Vec3::Zero();  // position (kPosition) or velocity (kVelocity), world
  double speed_cap = 0.0;      // m/s along a kPosition move; 0: the generator's limits
  bool request_rezero = false;
  bool record = false;
  ContactPoint contact;
  bool transitioned = false;
  State state = State::kIdle;
  Reason reason = Reason::kNone;
};

class Explorer {
 public:
  static constexpr std::uint16_t kTopPlane = 0xFFFF;

  Status Configure(const ExplorerConfig& config);
  // Begins from the current tip position.
  void Start(const Vec3& tip);
  void Stop();
  ExplorerOutputs Update(const ExplorerInputs& in);

  State state() const { return state_; }
  Phase phase() const { return phase_; }
  // Whether this state reads the contact solver's point and normal (the controller solves
  // only then: a transit, a back-off or a search uses the force alone).
  bool WantsContact() const { return state_ == State::kPress || state_ == State::kFollow; }
  // Finished, and every recorded contact out.
  bool done() const { return state_ == State::kDone && pending_.size() == 0; }
  // Stopped because every escape ran into something (the controller latches a safe stop).
  bool trapped() const { return trapped_; }
  // Since Start: planes left as unreachable from here (shaft contacts, undercuts), recorded
  // contacts dropped as possibly the shaft's, escapes along the free path.
  std::uint16_t unreachable() const { return unreachable_; }
  std::uint32_t contacts_dropped() const { return contacts_dropped_; }
  std::uint32_t escapes() const { return escape_.total(); }
  const PlanePlanner& planner() const { return planner_; }
  std::uint16_t planes_closed() const { return static_cast<std::uint16_t>(planner_.count()); }
  std::uint16_t planes_given_up() const { return planes_given_up_; }
  std::uint16_t top_contacts() const { return top_contacts_; }
  double stiffness() const { return stiffness_; }
  // The stiffest single press since Start (N/m; 0 before the first).
  double stiffest() const { return stiffest_; }
  // The presses' pooled stiffness, or 0 before the first press (or after a reading jump
  // restarted the pool): the force guard plans its stops with it.
  double stiffness_measured() const { return presses_ > 0 ? stiffness_ : 0.0; }
  std::uint32_t last_fit_samples() const { return fit_samples_; }
  // Since Start: follows left on a jump of the force reading (jump_floor_n), and the
  // largest one-sample step a follow saw as a fraction of its threshold (above 1 leaves).
  std::uint32_t reading_jumps() const { return reading_jumps_; }
  double largest_step_fraction() const { return largest_step_fraction_; }

 private:
  enum class After : std::uint8_t { kRezeroThenSearch, kTopProbe, kPlan, kFinish, kClosePlane };

  void Enter(State s, Reason r, ExplorerOutputs& out);
  void BeginTransit(After after, ExplorerOutputs& out, Reason reason);
  void AddWaypoint(const Vec3& p);
  bool Near(const Vec3& p) const;
  Vec3 Outward() const;  // horizontal, from the plane's centre to the tip
  // A position move to `target`, at near_transit_speed when `capped`.
  void PositionTarget(const Vec3& target, bool capped, ExplorerOutputs& out) const;
  void BeginGuarded(State s, const Vec3& direction, double travel, const Vec3& from,
                    ExplorerOutputs& out, Reason reason);
  void BeginPress(const Vec3& direction, ExplorerOutputs& out);
  void PlanNext(ExplorerOutputs& out);
  // The follow went round: the plane closes and the next is planned (a transit's first cycle).
  void ClosePlane(ExplorerOutputs& out);
  void StartTopProbe(ExplorerOutputs& out);
  void NextTopPoint(ExplorerOutputs& out);
  // `counts`: towards the give-up limit, and an empty plane (not one out of reach).
  void GiveUpPlane(ExplorerOutputs& out, Reason reason, bool counts = true);
  // Backs off (explore/back_off.h) along `away` (the measured force; zero to take
  // `fallback`); along `fallback` when the force is too small to give a direction; and
  // straight back against `pushing` (the direction a press pushes in; zero for none) when the
  // direction would go on along it. `force_n`: the force on the tip now.
  void BeginBackOff(const Vec3& away, const Vec3& pushing, const Vec3& fallback, double force_n,
                    ExplorerOutputs& out, Reason reason);
  // A back-off ended clear: on with what it backed off from.
  void BackedOff(ExplorerOutputs& out);
  void Record(const ExplorerInputs& in, ExplorerOutputs& out);
  void RecordAt(const Vec3& contact_point, const Vec3& tip_normal, double normal_force,
                const Vec3& tip_centre, ExplorerOutputs& out);
  void Dwell(const ExplorerInputs& in, ExplorerOutputs& out);
  bool OffTip(const ExplorerInputs& in);
  // The follow lost the surface: re-acquire it, or give the plane up after too many losses.
  void LoseSurface(const ExplorerInputs& in, ExplorerOutputs& out);
  // The follow cannot trust its reading of the surface (a faint or a jumping force): back
  // off along the last firm contact's normal, then re-zero and search; or give the plane up
  // after too many losses.
  void LeaveAndRezero(const ExplorerInputs& in, ExplorerOutputs& out, Reason reason);
  // Counts a loss of the surface; true (and the plane given up) past max_losses_per_plane.
  bool CountLoss(ExplorerOutputs& out);
  bool ReadingJumped(const ExplorerInputs& in);
  // A side contact on an undercut (the surface faces down): true, and the plane is being left.
  bool Undercut(const ExplorerInputs& in, ExplorerOutputs& out);
  // The held contacts were possibly the shaft's: dropped.
  void DropPending();
  // Every way out it knows ran into something: stop and hold, never push harder.
  void StopTrapped(ExplorerOutputs& out);
  // Leaves along the free path (explore/escape.h), or, without one, backs off along the
  // force.
  void BeginEscape(const ExplorerInputs& in, ExplorerOutputs& out, Reason reason);
  void UpdateEscape(const ExplorerInputs& in, ExplorerOutputs& out);

  void UpdateState(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateTransit(const ExplorerInputs& in, ExplorerOutputs& out);
  // A transit met the object (or arrived still touching it where a re-zero comes next): back
  // off and re-plan, escape past kMaxTransitHits, stop trapped past twice as many.
  void TransitHit(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateGuarded(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdatePress(const ExplorerInputs& in, ExplorerOutputs& out);
  void UpdateFollow(const ExplorerInputs& in, ExplorerOutputs& out);

  ExplorerConfig config_;
  PlanePlanner planner_;
  StiffnessFit fit_;
  State state_ = State::kIdle;
  Phase phase_ = Phase::kSides;
  After after_ = After::kPlan;
  Transit transit_;

  Vec3 direction_ = Vec3::Zero();  // of the guarded move or press
  Vec3 move_start_ = Vec3::Zero();
  double max_travel_ = 0.0;
  double stiffness_ = 2000.0;
  double stiffest_ = 0.0;
  bool top_probe_ = false;  // the press is a top probe
  int off_tip_cycles_ = 0;
  int rezero_cycles_ = 0;
  int top_face_cycles_ = 0;
  int settled_cycles_ = 0;
  Vec3 commanded_ = Vec3::Zero();  // the generator's position at this update
  int lost_cycles_ = 0;
  double weak_s_ = 0.0;    // s the follow's force has been under weak_contact_n
  double follow_s_ = 0.0;  // s since the follow began
  double plane_s_ = 0.0;   // s on the current plane (searching, pressing, following)
  int plane_losses_ = 0;   // contact losses while following the current plane
  std::uint32_t reading_jumps_ = 0;
  double largest_step_fraction_ = 0.0;
  // The back-off began on the way to a plane (before its last leg), or on that last leg
  // (at the plane's z, moving in to the search's start: the surface is nearer than planned).
  bool backoff_in_transit_ = false;
  bool backoff_at_plane_ = false;
  Reason backoff_reason_ = Reason::kNone;
  int transit_replans_ = 0;  // of the current plane, after unexpected contacts
  bool wide_rise_ = false;   // the next transit rises at search_radius (an overhang)

  // Following.
  bool plane_started_ = false;
  Vec3 first_follow_ = Vec3::Zero();
  double turned_ = 0.0;
  Vec3 last_normal_ = Vec3::UnitX();  // object outward, horizontal
  Vec3 last_record_ = Vec3::Zero();
  double travel_since_record_ = 0.0;
  double curvature_ = 0.0;  // rad/m
  double bend_turn_ = 0.0;
  ForceLoop force_loop_;
  double bend_travel_ = 0.0;
  std::uint32_t fit_samples_ = 0;
  double travel_filtered_ = 0.0;
  bool travel_primed_ = false;
  bool dwelling_ = false;  // a top touch holding at the setpoint
  int dwell_cycles_ = 0;
  int dwell_solved_ = 0;
  Vec3 dwell_point_ = Vec3::Zero();
  Vec3 dwell_normal_ = Vec3::Zero();
  double dwell_force_ = 0.0;
  double along_sum_ = 0.0;
  Vec3 press_start_ = Vec3::Zero();
  double press_s_ = 0.0;  // s since the press began
  int presses_ = 0;
  Vec3 last_tip_ = Vec3::Zero();
  Eigen::Vector2d plane_centroid_ = Eigen::Vector2d::Zero();  // search target

  // The contacts held back, the escape along the free path.
  PendingContacts pending_;
  Escape escape_;
  explore::BackOff backoff_;
  bool backoff_capped_ = false;  // the back-off runs at near_transit_speed
  int undercut_cycles_ = 0;
  int transit_hits_ = 0;  // transits that met the object since one last arrived
  bool trapped_ = false;
  std::uint16_t unreachable_ = 0;
  std::uint32_t contacts_dropped_ = 0;
  std::uint64_t now_ns_ = 0;  // this update's, for the contacts it records
  double point_sigma_ = 0.0;

  // Top probe.
  Eigen::Vector2d top_centre_ = Eigen::Vector2d::Zero();
  double top_ring_ = 0.0;
  double top_z_ = 0.0;
  double top_floor_z_ = 0.0;
  int top_index_ = 0;
  std::uint16_t top_contacts_ = 0;
  std::uint16_t planes_given_up_ = 0;
};

}  // namespace tactus::explore
