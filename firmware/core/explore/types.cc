#include "firmware/core/explore/types.h"

namespace tactus::explore {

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
    case State::kTopMove:
      return "top_move";
    case State::kTopPress:
      return "top_press";
    case State::kDwell:
      return "dwell";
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
    case Reason::kLeanOut:
      return "lean_out";
  }
  return "unknown";
}

}  // namespace tactus::explore
