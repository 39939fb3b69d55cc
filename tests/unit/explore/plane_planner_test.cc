// The explorer's plane choice: adaptive spacing, refinement between unlike contours, and
// the top found by halving the gap to an empty plane.
#include "firmware/core/explore/plane_planner.h"

#include <cmath>

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

// Closes a circular contour of radius r (m) at height z.
void ClosePlane(PlanePlanner& p, double z, double r) {
  p.Begin(z);
  for (int i = 0; i < 36; ++i) {
    const double a = i * 2.0 * 3.14159265358979323846 / 36.0;
    const Vec3 point(r * std::cos(a), r * std::sin(a), z);
    p.AddContact(point, point * ((r + 0.01) / r));
  }
  ASSERT_EQ(p.Close(), Status::kOk);
}

PlannerConfig Config() {
  PlannerConfig c;
  c.first_z = 0.012;
  c.min_step = 0.003;
  c.max_step = 0.015;
  c.max_radius_change = 0.002;
  c.max_z = 0.4;
  return c;
}

TEST(PlanePlanner, StraightBodyStepsAtTheMaximum) {
  PlanePlanner p;
  p.Reset(Config());
  double z = 0.0;
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  EXPECT_NEAR(z, 0.012, 1e-12);
  ClosePlane(p, 0.012, 0.0325);
  ClosePlane(p, 0.027, 0.0325);
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  EXPECT_NEAR(z, 0.042, 1e-9);
  EXPECT_NEAR(p.plane(1).radius, 0.0325, 1e-9);
  EXPECT_NEAR(p.plane(1).tip_radius_max, 0.0425, 1e-9);
}

TEST(PlanePlanner, SlopeShortensTheStep) {
  PlanePlanner p;
  p.Reset(Config());
  ClosePlane(p, 0.100, 0.030);
  ClosePlane(p, 0.110, 0.028);  // slope 0.2: 2 mm of radius per 10 mm
  double z = 0.0;
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  EXPECT_NEAR(z, 0.120, 1e-9);
  ClosePlane(p, 0.120, 0.0265);  // within 2 mm: no refinement, slope 0.15
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  EXPECT_NEAR(z, 0.120 + 0.002 / 0.15, 1e-9);
}

TEST(PlanePlanner, UnlikeNeighboursGetAPlaneBetween) {
  PlanePlanner p;
  p.Reset(Config());
  ClosePlane(p, 0.120, 0.0325);
  ClosePlane(p, 0.135, 0.0250);  // 7.5 mm apart in radius
  double z = 0.0;
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  EXPECT_NEAR(z, 0.1275, 1e-9);
  EXPECT_NEAR(p.BracketTipRadius(z), 0.0425, 1e-9);  // the wider neighbour's tip path
}

TEST(PlanePlanner, EmptyPlaneIsHalvedUntilTheTopIsFound) {
  PlanePlanner p;
  p.Reset(Config());
  ClosePlane(p, 0.180, 0.0145);
  ClosePlane(p, 0.195, 0.0145);
  double z = 0.0;
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  p.Begin(z);
  p.MarkEmpty();  // 0.210: nothing
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  EXPECT_NEAR(z, 0.2025, 1e-9);
  p.Begin(z);
  p.MarkEmpty();
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  EXPECT_NEAR(z, 0.19875, 1e-9);
  p.Begin(z);
  p.MarkEmpty();  // 3.75 mm above the top plane: below 2 * min_step
  EXPECT_TRUE(p.NextZ(z) == NextPlane::kTopFound);
}

TEST(PlanePlanner, APressesFacesLookingUpBelowTheFirstPlaneMoveItUpTwice) {
  // A cup whose flared base reads as a face looking up at the first plane: the next plane
  // goes max_step higher, twice; a third face, or any once a plane has closed, is the top.
  PlanePlanner p;
  p.Reset(Config());
  double z = 0.0;
  for (int k = 0; k < PlanePlanner::kFacesBelowFirst; ++k) {
    ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
    EXPECT_NEAR(z, 0.012 + 0.015 * k, 1e-12);
    p.Begin(z);
    p.MarkFace();
  }
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  EXPECT_NEAR(z, 0.042, 1e-12);
  p.Begin(z);
  p.MarkFace();
  EXPECT_TRUE(p.NextZ(z) == NextPlane::kTopFound);
  EXPECT_NEAR(p.empty_z(), 0.042, 1e-12);

  // Once a plane has closed, a face looking up is an empty plane: halved to the top.
  PlanePlanner q;
  q.Reset(Config());
  ClosePlane(q, 0.012, 0.03);
  ASSERT_TRUE(q.NextZ(z) == NextPlane::kPlane);
  q.Begin(z);
  q.MarkFace();
  EXPECT_NEAR(q.empty_z(), z, 1e-12);
  // And an empty first plane (no contact) is no object, as before.
  PlanePlanner r;
  r.Reset(Config());
  ASSERT_TRUE(r.NextZ(z) == NextPlane::kPlane);
  r.Begin(z);
  r.MarkEmpty();
  EXPECT_TRUE(r.NextZ(z) == NextPlane::kTopFound);
}

TEST(PlanePlanner, ANarrowHighestContourIsTheTop) {
  // A cone's apex: the contour shrinks below min_contour_radius (2 mm); no plane above.
  PlanePlanner p;
  p.Reset(Config());
  ClosePlane(p, 0.080, 0.0030);
  double z = 0.0;
  ASSERT_TRUE(p.NextZ(z) == NextPlane::kPlane);
  ClosePlane(p, z, 0.0015);
  EXPECT_TRUE(p.NextZ(z) == NextPlane::kTopFound);
  // With the rule off, the planner goes on upwards.
  PlannerConfig off = Config();
  off.min_contour_radius = 0.0;
  PlanePlanner q;
  q.Reset(off);
  ClosePlane(q, 0.080, 0.0030);
  ClosePlane(q, 0.083, 0.0015);
  EXPECT_TRUE(q.NextZ(z) == NextPlane::kPlane);
}

TEST(PlanePlanner, TooFewContactsDoNotClose) {
  PlanePlanner p;
  p.Reset(Config());
  p.Begin(0.05);
  p.AddContact(Vec3(0.03, 0, 0.05), Vec3(0.04, 0, 0.05));
  p.AddContact(Vec3(0, 0.03, 0.05), Vec3(0, 0.04, 0.05));
  EXPECT_EQ(p.Close(), Status::kNotEnoughData);
  EXPECT_EQ(p.count(), 0u);
}

TEST(PlanePlanner, ConfigRejectsBadSteps) {
  PlannerConfig c = Config();
  EXPECT_EQ(c.Validate(), Status::kOk);
  c.max_step = 0.001;  // below min_step
  EXPECT_EQ(c.Validate(), Status::kInvalidArgument);
  c = Config();
  c.min_step = std::nan("");
  EXPECT_EQ(c.Validate(), Status::kNotFinite);
}

}  // namespace
}  // namespace tactus::explore
