// What a mission may ask of the skills (issue 23, item 3): the explorer runs the skills and
// fires the transitions of its table (explore/transitions.h); a mission (the plane sweep,
// explore/sweep_mission.h) decides, on each event the explorer hands it, which skill begins
// next and with what, through the methods below. The explorer's outputs for the cycle are
// here too, as every begin writes them. Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "firmware/core/explore/contact_point.h"
#include "firmware/core/explore/plane_sweep.h"
#include "firmware/core/explore/transit.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

enum class MotionMode : std::uint8_t { kHold, kPosition, kVelocity };

struct ExplorerOutputs {
  MotionMode mode = MotionMode::kHold;
  Vec3 target = Vec3::Zero();  // position (kPosition) or velocity (kVelocity), world
  double speed_cap = 0.0;      // m/s along a kPosition move; 0: the generator's limits
  // The tool's tilt off its home orientation (pointing down): a rotation vector, world frame,
  // rad. The tool turns about the tip centre to it, synchronised with a kPosition move. The
  // plane sweep keeps it upright (zero) but on leaned planes (explore/lean.h).
  Vec3 tilt = Vec3::Zero();
  bool request_rezero = false;
  bool record = false;
  ContactPoint contact;
  bool transitioned = false;
  State state = State::kIdle;
  Reason reason = Reason::kNone;
};

// What a mission calls on its skills (the explorer; a test's fake), as the methods of the type
// it is instantiated with (explore/sweep_mission.h). Not a virtual interface: the M7's stack
// bound (tests/target/stack-bound) admits no indirect call on the control step's path.
//
//   State state() const;                  the state now
//   const Vec3& commanded() const;        the generator's position this update
//   const Wrist& wrist() const;           and the wrist's joints
//   Transit& transit();                   the transit whose waypoints a mission writes
//   void Go(Event, State to, ExplorerOutputs&);
//       the event in the state now, going to `to` (a state whose skill needs no beginning)
//   void BeginTransit(State to, Event, ExplorerOutputs&);
//       kTransit (to a plane), kTopTransit or kRetract, through transit()'s waypoints
//   void BeginRezero(State s, Event, ExplorerOutputs&);
//       kRezero (a plane's search next) or kTopRezero (a top touch next)
//   void BeginGuarded(State s, const Vec3& direction, double travel, const Vec3& from, Event,
//                     ExplorerOutputs&);
//       kGuardedMove, kReacquire, kSearch or kTopMove
//   void BeginBackOff(const Vec3& direction, double force_n, Event cause,
//                     PlaneSweep::BackedOffFrom from, ExplorerOutputs&);
//       along `direction` (a follow's last firm normal)
//   void Planned();                       a plan is made: the failed escapes count from zero
//   void Flush();                         everything the recorder holds back may go out

}  // namespace tactus::explore
