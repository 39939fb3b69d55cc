// The explorer's transition table (firmware/core/explore/transitions.h): one reason for each
// (state, event, next state), every state reachable and left, every event listed, and nothing
// the table does not list.
#include "firmware/core/explore/transitions.h"

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

constexpr int kEventCount = static_cast<int>(Event::kTrapped) + 1;

State StateAt(int i) { return static_cast<State>(i); }
Event EventAt(int i) { return static_cast<Event>(i); }

TEST(Transitions, EachStateEventAndNextStateHasOneRowAtMost) {
  std::size_t n = 0;
  const Transition* table = Transitions(&n);
  ASSERT_GT(n, 30u);
  int listed = 0;
  for (int f = 0; f < kStateCount; ++f) {
    for (int e = 0; e < kEventCount; ++e) {
      for (int t = 0; t < kStateCount; ++t) {
        int rows = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const Transition& r = table[i];
          if (r.event == EventAt(e) && (r.from & Of(StateAt(f))) != 0 &&
              (r.to & Of(StateAt(t))) != 0)
            ++rows;
        }
        EXPECT_LE(rows, 1) << StateName(StateAt(f)) << " " << EventName(EventAt(e)) << " "
                           << StateName(StateAt(t));
        listed += rows;
      }
    }
  }
  EXPECT_GT(listed, 100);
}

TEST(Transitions, EveryRowIsWellFormed) {
  std::size_t n = 0;
  const Transition* table = Transitions(&n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NE(table[i].from, 0u);
    EXPECT_NE(table[i].to, 0u);
    EXPECT_EQ(table[i].from & ~kAnyState, 0u);
    EXPECT_EQ(table[i].to & ~kAnyState, 0u);
    // The stop on a defect is the explorer's own, never a row's.
    EXPECT_TRUE(table[i].reason != Reason::kNoTransition);
  }
}

TEST(Transitions, EveryStateIsEnteredAndEveryEventListed) {
  std::size_t n = 0;
  const Transition* table = Transitions(&n);
  for (int s = 0; s < kStateCount; ++s) {
    bool entered = false, left = false;
    for (std::size_t i = 0; i < n; ++i) {
      entered = entered || (table[i].to & Of(StateAt(s))) != 0;
      // kStart and kStop leave any state: the ones a state leaves by itself count.
      const bool own = table[i].event != Event::kStart && table[i].event != Event::kStop;
      left = left || (own && (table[i].from & Of(StateAt(s))) != 0);
    }
    EXPECT_TRUE(entered) << StateName(StateAt(s));
    const bool rests = StateAt(s) == State::kIdle || StateAt(s) == State::kDone;
    EXPECT_TRUE(left || rests) << StateName(StateAt(s));
    EXPECT_FALSE(left && rests) << StateName(StateAt(s));
  }
  for (int e = 0; e < kEventCount; ++e) {
    bool listed = false;
    for (std::size_t i = 0; i < n; ++i) listed = listed || table[i].event == EventAt(e);
    EXPECT_TRUE(listed) << EventName(EventAt(e));
  }
}

TEST(Transitions, TheSweepsWaysAndTheirReasons) {
  // A search that crossed its plane empty: on to the next plane, or the top found.
  const Transition* t = FindTransition(State::kGuardedMove, Event::kPlaneEmpty, State::kTransit);
  ASSERT_TRUE(t != nullptr);
  EXPECT_TRUE(t->reason == Reason::kNoObject);
  t = FindTransition(State::kGuardedMove, Event::kPlaneEmpty, State::kTopTransit);
  ASSERT_TRUE(t != nullptr);
  EXPECT_TRUE(t->reason == Reason::kTopFound);
  // A closed plane's next one shows in the events.
  t = FindTransition(State::kClosePlane, Event::kPlanned, State::kTransit);
  ASSERT_TRUE(t != nullptr);
  EXPECT_TRUE(t->reason == Reason::kNextPlane);
  // A back-off still touching begins again for what it began for.
  t = FindTransition(State::kBackOff, Event::kShaftContact, State::kBackOff);
  ASSERT_TRUE(t != nullptr);
  EXPECT_TRUE(t->reason == Reason::kShaftContact);
  // A top transit re-zeros for a top touch, not for a side search.
  EXPECT_TRUE(FindTransition(State::kTopTransit, Event::kArrived, State::kTopRezero) != nullptr);
  EXPECT_TRUE(FindTransition(State::kTopTransit, Event::kArrived, State::kRezero) == nullptr);
}

TEST(Transitions, WhatTheTableDoesNotListIsNoTransition) {
  EXPECT_TRUE(FindTransition(State::kIdle, Event::kRezeroed, State::kFollow) == nullptr);
  // A follow never goes straight to a dwell, nor a top touch to a side follow.
  EXPECT_TRUE(FindTransition(State::kFollow, Event::kForceReached, State::kDwell) == nullptr);
  EXPECT_TRUE(FindTransition(State::kTopPress, Event::kForceReached, State::kFollow) == nullptr);
  // Nothing but a trapped tool or the end goes to done.
  for (int e = 0; e < kEventCount; ++e) {
    if (EventAt(e) == Event::kTrapped || EventAt(e) == Event::kArrived) continue;
    for (int f = 0; f < kStateCount; ++f)
      EXPECT_TRUE(FindTransition(StateAt(f), EventAt(e), State::kDone) == nullptr)
          << StateName(StateAt(f)) << " " << EventName(EventAt(e));
  }
}

TEST(Transitions, FireTransitionTakesAListedRowAndStopsOnAnUnlistedOne) {
  State s = State::kAwait;
  bool transitioned = false;
  Reason reason = Reason::kNone;
  EXPECT_TRUE(FireTransition(s, Event::kCommanded, State::kRezero, transitioned, reason));
  EXPECT_EQ(s, State::kRezero);
  EXPECT_TRUE(transitioned);
  EXPECT_EQ(reason, Reason::kCommanded);
  // A re-zero has no contact to report: not a row.
  EXPECT_FALSE(FireTransition(s, Event::kContact, State::kPress, transitioned, reason));
  EXPECT_EQ(s, State::kDone);
  EXPECT_TRUE(transitioned);
  EXPECT_EQ(reason, Reason::kNoTransition);
}

TEST(Transitions, FourStatesMoveIntoUntouchedSpace) {
  // The force guard plans these for the tip and the shaft together once a run has met the
  // shaft (ForceGuard::kTipAndShaft): the moves that seek a first contact, and no other.
  int moving = 0;
  for (int i = 0; i < kStateCount; ++i) {
    const State s = StateAt(i);
    const bool seeks = s == State::kGuardedMove || s == State::kReacquire || s == State::kSearch ||
                       s == State::kTopMove;
    EXPECT_EQ(MovesIntoUnknown(s), seeks) << StateName(s);
    moving += MovesIntoUnknown(s) ? 1 : 0;
  }
  EXPECT_EQ(moving, 4);
}

}  // namespace
}  // namespace tactus::explore
