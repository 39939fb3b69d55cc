// The guarded move (firmware/core/explore/guarded_move.h): along its direction until a
// contact or its travel, and never down to the floor; and the re-zero
// (firmware/core/explore/rezero.h), held until the conditioner is done.
#include "firmware/core/explore/guarded_move.h"

#include <cmath>

#include "firmware/core/explore/rezero.h"
#include "tests/support/test.h"

namespace tactus::explore {
namespace {

TEST(GuardedMove, MovesUntilAContactOrItsTravel) {
  GuardedMove g;
  g.Begin(Vec3(2.0, 0.0, 0.0), 0.05, Vec3(0.3, 0.0, 0.1), 0.015, 0.011);
  EXPECT_NEAR((g.Velocity() - Vec3(0.015, 0.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(g.Update(Vec3(0.33, 0.0, 0.1), false) == GuardedMove::Progress::kMoving);
  EXPECT_TRUE(g.Update(Vec3(0.33, 0.0, 0.1), true) == GuardedMove::Progress::kContact);
  // The travel counts along the direction only.
  EXPECT_TRUE(g.Update(Vec3(0.349, 0.2, 0.1), false) == GuardedMove::Progress::kMoving);
  EXPECT_TRUE(g.Update(Vec3(0.3501, 0.0, 0.1), false) == GuardedMove::Progress::kMaxTravel);
  // A contact counts before the travel.
  EXPECT_TRUE(g.Update(Vec3(0.40, 0.0, 0.1), true) == GuardedMove::Progress::kContact);
}

TEST(GuardedMove, ADownwardMoveEndsAboveTheFloor) {
  GuardedMove g;
  const double floor_z = 0.011;
  g.Begin(-Vec3::UnitZ(), 1.0, Vec3(0.3, 0.0, 0.05), 0.015, floor_z);
  EXPECT_NEAR(g.travel(), 0.05 - floor_z - GuardedMove::kFloorArrival, 1e-15);
  EXPECT_TRUE(g.Update(Vec3(0.3, 0.0, floor_z + 0.001), false) == GuardedMove::Progress::kMoving);
  EXPECT_TRUE(g.Update(Vec3(0.3, 0.0, floor_z + 0.9 * GuardedMove::kFloorArrival), false) ==
              GuardedMove::Progress::kMaxTravel);
  // A slanted one too, by its vertical part; a short one keeps its own travel.
  g.Begin(Vec3(1.0, 0.0, -1.0), 1.0, Vec3(0.3, 0.0, 0.05), 0.015, floor_z);
  EXPECT_NEAR(g.travel(), (0.05 - floor_z - GuardedMove::kFloorArrival) * std::sqrt(2.0), 1e-12);
  g.Begin(-Vec3::UnitZ(), 0.01, Vec3(0.3, 0.0, 0.05), 0.015, floor_z);
  EXPECT_NEAR(g.travel(), 0.01, 1e-15);
  // Upward or level, the floor does not cut in.
  g.Begin(Vec3::UnitZ(), 0.2, Vec3(0.3, 0.0, 0.05), 0.015, floor_z);
  EXPECT_NEAR(g.travel(), 0.2, 1e-15);
}

TEST(Rezero, HoldsItsCyclesAndUntilTheConditionerIsDone) {
  Rezero r;
  r.Begin();
  // Not before kMinCycles, even if the conditioner says done.
  for (int i = 0; i < Rezero::kMinCycles; ++i)
    EXPECT_TRUE(r.Update(false) == Rezero::Progress::kHolding);
  EXPECT_TRUE(r.Update(true) == Rezero::Progress::kHolding);  // still at it
  EXPECT_TRUE(r.Update(false) == Rezero::Progress::kDone);
  r.Begin();  // again from the start
  EXPECT_TRUE(r.Update(false) == Rezero::Progress::kHolding);
}

}  // namespace
}  // namespace tactus::explore
