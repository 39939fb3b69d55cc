// The explorer's vocabulary, shared by its skills (press, follow, dwell, back-off, transit,
// escape) and by whatever reads its events: the states, the reasons a transition carries,
// the phase of a run, and the inputs each update reads. Allocation-free.
#pragma once

#include <cmath>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"

namespace tactus::explore {

// The horizontal part of a world vector (the planes are horizontal).
inline Vec3 Horizontal(const Vec3& v) { return {v.x(), v.y(), 0.0}; }
// A point of the plane at height z over `xy`, and the horizontal unit vector at an azimuth.
inline Vec3 At(const Eigen::Vector2d& xy, double z) { return {xy.x(), xy.y(), z}; }
inline Eigen::Vector2d Dir(double azimuth) { return {std::cos(azimuth), std::sin(azimuth)}; }
// The signed angle from horizontal unit a to b (anticlockwise positive). A follow's normal
// turns by hundredths of a radian a cycle: there the series of asin on the cross product
// (error below 1e-13 rad at 0.05 rad) spares the M7's software atan2 every cycle.
inline double TurnBetween(const Vec3& a, const Vec3& b) {
  const double s = a.x() * b.y() - a.y() * b.x();
  const double c = a.x() * b.x() + a.y() * b.y();
  if (c > 0.0 && std::abs(s) < 0.05) {
    const double s2 = s * s;
    return s * (1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0))));
  }
  return std::atan2(s, c);
}

enum class State : std::uint8_t {
  kIdle,
  kTransit,      // position moves through waypoints to a plane (the first approach, the next)
  kRezero,       // holding still while the F/T bias is re-zeroed, before a plane's search
  kGuardedMove,  // searching along a direction until contact or max travel
  kPress,        // pressing on to the force setpoint, measuring the local stiffness
  kFollow,       // tangent following with force regulation
  kReacquire,    // contact lost: back along the last normal
  kSearch,       // another search direction: towards the plane's centroid
  kBackOff,      // away from an off-tip or unexpected contact
  kEscape,       // a back-off ran into something: back along the free path it came by
  kTopMove,      // a top touch: down over a top point until contact
  kTopPress,     // a top touch: on to the force setpoint, on a face that looks up
  kDwell,        // a top touch held still at the setpoint, its solutions averaged
  kClosePlane,   // one cycle, braking: the plane's contour closes and the next is planned
  kTopTransit,   // position moves through waypoints over a top point
  kTopRezero,    // the re-zero before a top touch
  kRetract,      // the way up at the end of the run
  kAwait,        // the host's mission (explore/host_mission.h): holding for its next skill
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
  kLeanOut,        // out of reach upright: the plane tried again with the shaft leaning out
  kNextPlane,      // a closed plane's next one planned
  kNoTransition,   // an event the transition table does not list: stopped (a defect)
  kCommanded,      // the host's mission began a skill it sent
  kTouched,        // a host-commanded touch held its contact and recorded it
};

// What happened, as a skill or the sweep reports it. With the state it happened in and the
// state the explorer goes to for it, the transition table (explore/transitions.h) gives the
// reason the events show.
enum class Event : std::uint8_t {
  kStart,
  kStop,
  kArrived,            // a transit at its last waypoint, at rest (and free where it must be)
  kRezeroed,           // the bias taken again
  kContact,            // a guarded move's contact
  kContactAgain,       // the same, on a plane whose follow has begun
  kMaxTravel,          // a guarded move's travel used up
  kPlaneEmpty,         // a search crossed the plane without a contact
  kForceReached,       // a press at the setpoint
  kContactLost,        // a press or follow lost the contact, or a press was held short
  kFaint,              // a follow's force faint too long while the detector reads a contact
  kReadingJumped,      // a follow's force reading jumped (a sensor fault)
  kTopFace,            // a face that looks up: this height is above the sides here
  kPlaneClosed,        // a follow went round
  kPlanned,            // the next plane, the top probe or the end planned after a closed plane
  kPlaneGivenUp,       // a plane too long, lost too often, or whose contour would not close
  kTopMissed,          // a top touch found nothing it could hold
  kTopContact,         // a top touch's dwell done
  kShaftContact,       // a contact off the tip
  kUndercut,           // a side contact on a face that looks down
  kUnexpectedContact,  // a transit met the object (or arrived touching where it must not)
  kWedged,             // a back-off or an escape ran into something
  kBackedOff,          // a back-off ended clear
  kLeanOut,            // a plane out of reach upright, tried again leaning out
  kEscaped,            // an escape got out
  kTrapped,            // every way out ran into something
  kCommanded,          // the host sent a skill and the mission accepted it
  kTouched,            // a touch's dwell done, its contact recorded
};

const char* StateName(State s);
const char* ReasonName(Reason r);
const char* EventName(Event e);
// The states that move the tool on into space nothing has touched yet, up to a first contact:
// a guarded move, a re-acquire, a search and a top touch's descent.
bool MovesIntoUnknown(State s);

enum class Phase : std::uint8_t { kSides, kTop };

// The wrist's two joints that a lean round a circle turns, as commanded (rad; explore/lean.h).
struct Wrist {
  double j4 = 0.0;
  double j6 = 0.0;
};

struct ExplorerInputs {
  double dt = 0.0035;                      // s since the last update (the arm cycle)
  std::uint64_t now_ns = 0;                // the controller's clock (recorded contacts carry it)
  Vec3 tip = Vec3::Zero();                 // measured tip centre, world
  Vec3 commanded = Vec3::Zero();           // the generator's position, world
  Vec3 commanded_velocity = Vec3::Zero();  // world
  // The generator's tilt of the tool and its rate (explore/lean.h), rad and rad/s.
  Vec3 commanded_tilt = Vec3::Zero();
  Vec3 commanded_tilt_velocity = Vec3::Zero();
  Wrist wrist;
  // rad/s: the force guard's turn rate for the tool pressed at the force setpoint
  // (ForceGuard::TurnRateCap); a leaned follow's lean turns no faster. 0: no such limit.
  double turn_rate = 0.0;
  bool in_contact = false;    // the contact detector
  bool rezeroing = false;     // the conditioner is still re-zeroing
  Vec3 force = Vec3::Zero();  // conditioned force on the tip, world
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

// The commanded motion has stopped: a plan's end (pinned at zero) or a brake's (rounding
// of ~1e-17 m/s left). The step before a jerk-limited stop still moves at ~6e-4 m/s, so
// any threshold between those picks the same step on every platform (the host/target
// equivalence rests on it); 1e-11 m/s is also below the generator's rest (1e-9 of 0.08).
inline bool AtRest(const ExplorerInputs& in) {
  return in.commanded_velocity.norm() < 1e-11 && in.commanded_tilt_velocity.norm() < 1e-11;
}

// The tool's pose on a transit's waypoint or on the path it came by: the tip centre, the tool's
// tilt there (a rotation vector, world; zero upright), and the lean's unwrapped azimuth it
// stands for (explore/lean.h; Lean::Adopt takes it back as the tool heads there).
struct Waypoint {
  Vec3 position = Vec3::Zero();
  Vec3 tilt = Vec3::Zero();
  double azimuth = 0.0;
};

// Where moves near the object run at near-transit speed: below the safe height and inside
// the search circle round the plane's centre.
struct NearZone {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;  // m
  double safe_z = 0.0;  // m
  bool Near(const Vec3& p) const {
    return p.z() < safe_z - 1e-3 && (p.head<2>() - centre).norm() < radius - 1e-3;
  }
};

}  // namespace tactus::explore
