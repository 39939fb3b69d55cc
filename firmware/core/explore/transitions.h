// The explorer's transition table (issue 23): every transition the plane sweep makes, as
// (the state it happens in, the event, the state it goes to) -> the reason its event carries.
// Each reason is set here and nowhere else. Where what comes next is the sweep's choice (the
// next plane, the top probe, the end: PlaneSweep and TopProbe decide), the table lists each
// way the event may go, so the explorer asks for the one its plan chose and the table says
// whether that is a transition at all. Allocation-free; constexpr data, searched only as a
// transition happens (not every cycle).
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/explore/types.h"

namespace tactus::explore {

// A set of states, as a bit mask over State's values.
using StateSet = std::uint32_t;
constexpr StateSet Of(State s) { return StateSet{1} << static_cast<unsigned>(s); }
template <typename... Rest>
constexpr StateSet Of(State s, Rest... rest) {
  return Of(s) | Of(rest...);
}
constexpr int kStateCount = static_cast<int>(State::kDone) + 1;
static_assert(kStateCount <= 32, "StateSet holds at most 32 states");
constexpr StateSet kAnyState = (StateSet{1} << kStateCount) - 1;

struct Transition {
  StateSet from;  // the states the event may happen in
  Event event;
  StateSet to;    // the states it may lead to (the sweep's choice among them)
  Reason reason;  // what the event shows; kNone: no event (none is listed so today)
};

// The table, and the row for (from, event, to); nullptr when none lists it.
const Transition* Transitions(std::size_t* count);
const Transition* FindTransition(State from, Event event, State to);
// The one way a mission (the explorer, the host's) changes state: `event` in `state`, going
// to `to`. Sets `state`, and `transitioned` and `reason` as the row says; false for an event
// the table does not list there (a defect): `state` is then kDone with kNoTransition, and the
// caller stops as a trapped tool does.
bool FireTransition(State& state, Event event, State to, bool& transitioned, Reason& reason);

}  // namespace tactus::explore
