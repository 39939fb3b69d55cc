// The dwell (firmware/core/explore/dwell.h): held for its cycles, the solved ones averaged;
// a brief loss of contact presses on, a longer one ends it.
#include "firmware/core/explore/dwell.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

ExplorerInputs Touch(const Vec3& point, const Vec3& normal, double force) {
  ExplorerInputs in;
  in.in_contact = true;
  in.contact_status = Status::kOk;
  in.contact_point = point;
  in.tip_normal = normal;
  in.normal_force = force;
  return in;
}

TEST(Dwell, AveragesTheSolvedCycles) {
  Dwell d;
  d.Begin(4);
  const Vec3 down(0.0, 0.0, -1.0);
  EXPECT_TRUE(d.Update(Touch(Vec3(0.001, 0.0, 0.03), down, 1.4)) == Dwell::Progress::kHolding);
  EXPECT_TRUE(d.Update(Touch(Vec3(-0.001, 0.0, 0.03), down, 1.6)) == Dwell::Progress::kHolding);
  ExplorerInputs unsolved = Touch(Vec3(0.5, 0.5, 0.5), down, 9.0);
  unsolved.contact_status = Status::kOffTip;  // held, not summed
  EXPECT_TRUE(d.Update(unsolved) == Dwell::Progress::kHolding);
  EXPECT_TRUE(d.Update(Touch(Vec3(0.0, 0.0, 0.03), down, 1.5)) == Dwell::Progress::kDone);
  ASSERT_TRUE(d.solved());
  EXPECT_NEAR((d.point() - Vec3(0.0, 0.0, 0.03)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.normal() - down).norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.force(), 1.5, 1e-12);
}

TEST(Dwell, NoSolutionIsNoPoint) {
  Dwell d;
  d.Begin(0);  // at least one cycle
  ExplorerInputs unsolved = Touch(Vec3::Zero(), Vec3::UnitZ(), 1.0);
  unsolved.contact_status = Status::kInconsistent;
  EXPECT_TRUE(d.Update(unsolved) == Dwell::Progress::kDone);
  EXPECT_FALSE(d.solved());
}

TEST(Dwell, ABriefLossPressesOnALongerOneEndsIt) {
  Dwell d;
  d.Begin(3);
  ExplorerInputs free;
  free.in_contact = false;
  const ExplorerInputs touch = Touch(Vec3::Zero(), -Vec3::UnitZ(), 1.5);
  EXPECT_TRUE(d.Update(touch) == Dwell::Progress::kHolding);
  EXPECT_TRUE(d.Update(free) == Dwell::Progress::kTouchLost);  // not a held cycle
  EXPECT_TRUE(d.Update(touch) == Dwell::Progress::kHolding);
  for (int i = 1; i < Dwell::kLostCycles; ++i)
    EXPECT_TRUE(d.Update(free) == Dwell::Progress::kTouchLost);
  EXPECT_TRUE(d.Update(free) == Dwell::Progress::kLost);
}

}  // namespace
}  // namespace tactus::explore
