#include "firmware/core/explore/types.h"

namespace tactus::explore {

bool MovesIntoUnknown(State s) {
  return s == State::kGuardedMove || s == State::kReacquire || s == State::kSearch ||
         s == State::kTopMove;
}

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
    case State::kClosePlane:
      return "close_plane";
    case State::kTopTransit:
      return "top_transit";
    case State::kTopRezero:
      return "top_rezero";
    case State::kRetract:
      return "retract";
    case State::kAwait:
      return "await";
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
    case Reason::kNextPlane:
      return "next_plane";
    case Reason::kNoTransition:
      return "no_transition";
    case Reason::kCommanded:
      return "commanded";
    case Reason::kTouched:
      return "touched";
  }
  return "unknown";
}

const char* EventName(Event e) {
  switch (e) {
    case Event::kStart:
      return "start";
    case Event::kStop:
      return "stop";
    case Event::kArrived:
      return "arrived";
    case Event::kRezeroed:
      return "rezeroed";
    case Event::kContact:
      return "contact";
    case Event::kContactAgain:
      return "contact_again";
    case Event::kMaxTravel:
      return "max_travel";
    case Event::kPlaneEmpty:
      return "plane_empty";
    case Event::kForceReached:
      return "force_reached";
    case Event::kContactLost:
      return "contact_lost";
    case Event::kFaint:
      return "faint";
    case Event::kReadingJumped:
      return "reading_jumped";
    case Event::kTopFace:
      return "top_face";
    case Event::kPlaneClosed:
      return "plane_closed";
    case Event::kPlanned:
      return "planned";
    case Event::kPlaneGivenUp:
      return "plane_given_up";
    case Event::kTopMissed:
      return "top_missed";
    case Event::kTopContact:
      return "top_contact";
    case Event::kShaftContact:
      return "shaft_contact";
    case Event::kUndercut:
      return "undercut";
    case Event::kUnexpectedContact:
      return "unexpected_contact";
    case Event::kWedged:
      return "wedged";
    case Event::kBackedOff:
      return "backed_off";
    case Event::kLeanOut:
      return "lean_out";
    case Event::kEscaped:
      return "escaped";
    case Event::kTrapped:
      return "trapped";
    case Event::kCommanded:
      return "commanded";
    case Event::kTouched:
      return "touched";
  }
  return "unknown";
}

}  // namespace tactus::explore
