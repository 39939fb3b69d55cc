#include "firmware/core/explore/transitions.h"

namespace tactus::explore {
namespace {

using S = State;
using E = Event;
using R = Reason;

// Where a plane's end leads: the next plane's transit, the top probe's first point, or the
// way up (no plane closed to probe above, or no top point left).
constexpr StateSet kPlanned = Of(S::kTransit, S::kTopTransit, S::kRetract);
// The next top point, or the way up after the last.
constexpr StateSet kNextTop = Of(S::kTopTransit, S::kRetract);
constexpr StateSet kSearching = Of(S::kGuardedMove, S::kReacquire, S::kSearch);
constexpr StateSet kTopTouch = Of(S::kTopMove, S::kTopPress, S::kDwell);
constexpr StateSet kTouching = Of(S::kPress, S::kTopPress, S::kDwell, S::kFollow);
constexpr StateSet kSide = Of(S::kPress, S::kFollow);
constexpr StateSet kTransits = Of(S::kTransit, S::kTopTransit, S::kRetract);
// A plane's own states: its time runs in them (PlaneSweep::Tick), and a close that fails
// gives it up too.
constexpr StateSet kPlane =
    Of(S::kGuardedMove, S::kReacquire, S::kSearch, S::kPress, S::kFollow, S::kClosePlane);
constexpr StateSet kWayOut = Of(S::kBackOff, S::kEscape);

constexpr Transition kTable[] = {
    {kAnyState, E::kStart, Of(S::kTransit, S::kAwait), R::kStarted},
    {kAnyState, E::kStop, Of(S::kIdle), R::kStopped},
    // Transits and re-zeros.
    {Of(S::kTransit), E::kArrived, Of(S::kRezero), R::kArrived},
    {Of(S::kTopTransit), E::kArrived, Of(S::kTopRezero), R::kArrived},
    {Of(S::kRetract), E::kArrived, Of(S::kDone), R::kFinished},
    {Of(S::kRezero), E::kRezeroed, Of(S::kGuardedMove), R::kRezeroed},
    {Of(S::kTopRezero), E::kRezeroed, Of(S::kTopMove), R::kRezeroed},
    // Searching for the surface.
    {kSearching, E::kContact, Of(S::kPress), R::kContact},
    {kSearching, E::kContactAgain, Of(S::kPress), R::kReacquired},
    {Of(S::kTopMove), E::kContact, Of(S::kTopPress), R::kContact},
    {Of(S::kReacquire), E::kMaxTravel, Of(S::kSearch), R::kMaxTravel},
    {Of(S::kGuardedMove, S::kSearch), E::kMaxTravel, kPlanned, R::kMaxTravel},
    {Of(S::kGuardedMove), E::kPlaneEmpty, Of(S::kTransit, S::kRetract), R::kNoObject},
    {Of(S::kGuardedMove), E::kPlaneEmpty, Of(S::kTopTransit), R::kTopFound},
    // Pressing and following.
    {Of(S::kPress), E::kForceReached, Of(S::kFollow), R::kForceReached},
    {Of(S::kTopPress), E::kForceReached, Of(S::kDwell), R::kForceReached},
    {kSide, E::kContactLost, Of(S::kReacquire, S::kBackOff), R::kContactLost},
    {Of(S::kFollow), E::kFaint, Of(S::kBackOff), R::kContactLost},
    {Of(S::kFollow), E::kReadingJumped, Of(S::kBackOff), R::kReadingJumped},
    {kSide, E::kTopFace, kPlanned, R::kNoObject},
    {Of(S::kFollow), E::kPlaneClosed, Of(S::kClosePlane), R::kPlaneClosed},
    {Of(S::kClosePlane), E::kPlanned, Of(S::kTransit), R::kNextPlane},
    {Of(S::kClosePlane), E::kPlanned, Of(S::kTopTransit), R::kTopFound},
    {Of(S::kClosePlane), E::kPlanned, Of(S::kRetract), R::kNoObject},
    {kPlane, E::kPlaneGivenUp, kPlanned, R::kPlaneGivenUp},
    // The top probe.
    {kTopTouch, E::kTopMissed, kNextTop, R::kTopMissed},
    {Of(S::kDwell), E::kTopContact, kNextTop, R::kTopContact},
    // Contacts that are not the surface's, and the ways out of them. A back-off still pressed
    // at its end backs off again for what it began for, so those rows list kBackOff too.
    {kTouching | Of(S::kBackOff), E::kShaftContact, Of(S::kBackOff), R::kShaftContact},
    {kSide | Of(S::kBackOff), E::kUndercut, Of(S::kBackOff), R::kUndercut},
    {Of(S::kBackOff), E::kContactLost, Of(S::kBackOff), R::kContactLost},
    {Of(S::kBackOff), E::kFaint, Of(S::kBackOff), R::kContactLost},
    {Of(S::kBackOff), E::kReadingJumped, Of(S::kBackOff), R::kReadingJumped},
    {kTransits | Of(S::kBackOff), E::kUnexpectedContact, Of(S::kBackOff, S::kEscape),
     R::kUnexpectedContact},
    {kWayOut, E::kWedged, Of(S::kBackOff, S::kEscape), R::kUnexpectedContact},
    {kTransits | kWayOut, E::kTrapped, Of(S::kDone), R::kTrapped},
    {Of(S::kBackOff), E::kBackedOff, Of(S::kRezero) | kPlanned, R::kBackedOff},
    {Of(S::kBackOff), E::kLeanOut, Of(S::kTransit), R::kLeanOut},
    {Of(S::kEscape), E::kEscaped, kPlanned, R::kEscaped},
    // The host's mission (explore/host_mission.h): each skill the host sends begins in await
    // and ends there (a move arrived, a touch missed or backed off after its contact).
    {Of(S::kAwait), E::kCommanded, Of(S::kTransit, S::kRezero), R::kCommanded},
    {Of(S::kTransit), E::kArrived, Of(S::kAwait), R::kArrived},
    {Of(S::kGuardedMove), E::kMaxTravel, Of(S::kAwait), R::kMaxTravel},
    {Of(S::kPress), E::kForceReached, Of(S::kDwell), R::kForceReached},
    {Of(S::kDwell), E::kTouched, Of(S::kBackOff), R::kTouched},
    {Of(S::kDwell), E::kContactLost, Of(S::kBackOff), R::kContactLost},
    {Of(S::kBackOff), E::kBackedOff, Of(S::kAwait), R::kBackedOff},
};

}  // namespace

const Transition* Transitions(std::size_t* count) {
  *count = sizeof(kTable) / sizeof(kTable[0]);
  return kTable;
}

const Transition* FindTransition(State from, Event event, State to) {
  for (const Transition& t : kTable) {
    if (t.event == event && (t.from & Of(from)) != 0 && (t.to & Of(to)) != 0) return &t;
  }
  return nullptr;
}

bool FireTransition(State& state, Event event, State to, bool& transitioned, Reason& reason) {
  const Transition* t = FindTransition(state, event, to);
  if (t == nullptr) {
    state = State::kDone;
    transitioned = true;
    reason = Reason::kNoTransition;
    return false;
  }
  state = to;
  transitioned = t->reason != Reason::kNone;
  reason = t->reason;
  return true;
}

}  // namespace tactus::explore
