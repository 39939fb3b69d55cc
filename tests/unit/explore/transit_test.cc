// The transit (firmware/core/explore/transit.h): a brake to rest, then each waypoint reached
// at rest in turn; a contact once the tip has been free is a hit, so is a growing force while
// a contact is still being left, and arriving touching where the tip must arrive free.
#include "firmware/core/explore/transit.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

const Vec3 kA(0.40, 0.0, 0.10);
const Vec3 kB(0.40, 0.0, 0.05);
const Vec3 kC(0.42, 0.0, 0.05);
const Vec3 kNoTilt = Vec3::Zero();

Transit ThreeLegs(bool arrive_free) {
  Transit t;
  EXPECT_EQ(t.Configure({1.5}), Status::kOk);
  t.Clear();
  t.Add(kA, false);
  t.Add(kB, true);
  t.Add(kC, true);
  t.Begin(arrive_free);
  return t;
}

TEST(Transit, RefusesABadConfiguration) {
  Transit t;
  EXPECT_EQ(t.Configure({0.0}), Status::kInvalidArgument);
  EXPECT_EQ(t.Configure({std::nan("")}), Status::kNotFinite);
}

TEST(Transit, BrakesToRestThenReachesEachWaypointAtRest) {
  Transit t = ThreeLegs(false);
  EXPECT_EQ(t.count(), 3);
  const Vec3 start(0.38, 0.0, 0.10);
  // Still moving from the follow: hold until at rest.
  EXPECT_EQ(t.Update(start, kNoTilt, false, false, 0.0), Transit::Progress::kBraking);
  EXPECT_EQ(t.Update(start, kNoTilt, true, false, 0.0), Transit::Progress::kMoving);
  EXPECT_TRUE(t.Target() == kA);
  EXPECT_FALSE(t.capped());
  // There but not at rest yet: still the same leg.
  EXPECT_EQ(t.Update(kA, kNoTilt, false, false, 0.0), Transit::Progress::kMoving);
  EXPECT_EQ(t.index(), 0);
  EXPECT_EQ(t.Update(kA, kNoTilt, true, false, 0.0), Transit::Progress::kMoving);
  EXPECT_TRUE(t.Target() == kB);
  EXPECT_TRUE(t.capped());
  EXPECT_EQ(t.Update(kB, kNoTilt, true, false, 0.0), Transit::Progress::kMoving);
  EXPECT_TRUE(t.last_leg());
  EXPECT_EQ(t.Update(kC, kNoTilt, true, false, 0.0), Transit::Progress::kArrived);
  EXPECT_TRUE(t.Target() == kC);  // the last, once arrived
}

TEST(Transit, AContactOnceFreeIsAHitAndOneBeingLeftOnlyWhenItGrows) {
  Transit t = ThreeLegs(false);
  // It begins still touching what it leaves (a plane just closed): no hit at 2 N...
  EXPECT_EQ(t.Update(kA, kNoTilt, true, true, 2.0), Transit::Progress::kMoving);
  // ...but past twice the setpoint there is.
  EXPECT_EQ(t.Update(kA, kNoTilt, true, true, 3.1), Transit::Progress::kHit);
  // Free once, any contact after is a hit.
  t.Begin(false);
  EXPECT_EQ(t.Update(kA, kNoTilt, true, false, 0.0), Transit::Progress::kMoving);
  EXPECT_EQ(t.Update(kA, kNoTilt, true, true, 0.2), Transit::Progress::kHit);
}

TEST(Transit, ArrivingTouchingWhereTheTipMustArriveFreeIsAHit) {
  const bool cases[] = {true, false};
  for (const bool arrive_free : cases) {
    Transit t = ThreeLegs(arrive_free);
    EXPECT_EQ(t.Update(kA, kNoTilt, true, true, 1.5),
              Transit::Progress::kMoving);  // leaving a contact
    EXPECT_EQ(t.Update(kB, kNoTilt, true, true, 1.5),
              Transit::Progress::kMoving);  // dragged along it
    // At the last waypoint, still pressed at 1.5 N (below the hit's 3 N).
    EXPECT_EQ(t.Update(kC, kNoTilt, true, true, 1.5),
              arrive_free ? Transit::Progress::kArrivedTouching : Transit::Progress::kArrived);
  }
  // A force of 0.5 N without the detector's contact counts as touching too; 0.4 N does not.
  Transit t = ThreeLegs(true);
  t.Update(kA, kNoTilt, true, false, 0.0);
  t.Update(kB, kNoTilt, true, false, 0.0);
  EXPECT_EQ(t.Update(kC, kNoTilt, true, false, 0.5), Transit::Progress::kArrivedTouching);
  t = ThreeLegs(true);
  t.Update(kA, kNoTilt, true, false, 0.0);
  t.Update(kB, kNoTilt, true, false, 0.0);
  EXPECT_EQ(t.Update(kC, kNoTilt, true, false, 0.4), Transit::Progress::kArrived);
}

// Hits since a transit last arrived: back off up to kMaxHits, then escape, past twice as many
// stop trapped; an arrival starts the count again, a new set of waypoints does not.
TEST(Transit, HitsWithoutAnArrivalEscapeThenStopTrapped) {
  Transit t = ThreeLegs(false);
  for (int i = 0; i < Transit::kMaxHits; ++i) {
    EXPECT_TRUE(t.Hit() == Transit::AfterHit::kBackOff);
    t.Clear();  // the next transit
  }
  for (int i = 0; i < Transit::kMaxHits; ++i) EXPECT_TRUE(t.Hit() == Transit::AfterHit::kEscape);
  EXPECT_TRUE(t.Hit() == Transit::AfterHit::kTrapped);
  t.ResetHits();
  EXPECT_TRUE(t.Hit() == Transit::AfterHit::kBackOff);
}

TEST(Transit, AWaypointThatTurnsTheToolIsReachedOnlyWhenTheTurnIs) {
  Transit t;
  ASSERT_EQ(t.Configure({1.5}), Status::kOk);
  const Vec3 lean(0.0, 0.5, 0.0);
  t.Add(kA, false);
  t.Add(kA, false, lean);  // the tool turns where it is
  t.Begin(false);
  EXPECT_EQ(t.Update(kA, kNoTilt, true, false, 0.0), Transit::Progress::kMoving);
  EXPECT_EQ(t.index(), 1);
  EXPECT_TRUE(t.TargetTilt() == lean);
  // There, but not turned yet; turned, but still turning; turned and at rest.
  EXPECT_EQ(t.Update(kA, 0.5 * lean, true, false, 0.0), Transit::Progress::kMoving);
  EXPECT_EQ(t.Update(kA, lean, false, false, 0.0), Transit::Progress::kMoving);
  EXPECT_EQ(t.Update(kA, lean, true, false, 0.0), Transit::Progress::kArrived);
}

TEST(Transit, TakesAtMostItsWaypoints) {
  Transit t;
  ASSERT_EQ(t.Configure({1.5}), Status::kOk);
  for (int i = 0; i < Transit::kMaxWaypoints + 2; ++i) t.Add(Vec3(0.4, 0.0, 0.01 * i), false);
  EXPECT_EQ(t.count(), Transit::kMaxWaypoints);
  EXPECT_TRUE(t.Last() == Vec3(0.4, 0.0, 0.01 * (Transit::kMaxWaypoints - 1)));
}

}  // namespace
}  // namespace tactus::explore
