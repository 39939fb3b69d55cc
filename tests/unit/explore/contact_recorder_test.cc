// The contact recorder (firmware/core/explore/contact_recorder.h): a contact becomes a point
// on the undeformed surface, stamped; held back, released on a flush, dropped and counted.
#include "firmware/core/explore/contact_recorder.h"

#include "tests/support/test.h"

namespace tactus::explore {
namespace {

TEST(ContactRecorder, RemovesTheDeformationAlongTheNormalAndStampsThePoint) {
  ContactRecorder r;
  r.Stamp(123456789u, 4e-5);
  // A contact on the tip's +x side: the object's outward normal is -x, and the surface
  // undeformed lies 2 N / 4000 N/m = 0.5 mm further along +x.
  const ContactPoint c = r.Make(Vec3(0.40, 0.0, 0.05), Vec3::UnitX(), 2.0, 4000.0, 3);
  EXPECT_NEAR(c.point.x(), 0.40 - 0.0005, 1e-12);
  EXPECT_NEAR(c.normal.x(), -1.0, 1e-12);
  EXPECT_NEAR(c.deformation, 0.0005, 1e-12);
  EXPECT_NEAR(c.stiffness, 4000.0, 0.0);
  EXPECT_NEAR(c.normal_force, 2.0, 0.0);
  EXPECT_EQ(c.plane, 3);
  EXPECT_TRUE(c.measured_ns == 123456789u);
  EXPECT_NEAR(c.point_sigma, 4e-5, 0.0);
}

TEST(ContactRecorder, CapsTheDeformationAndTakesNoNegativeForce) {
  ContactRecorder r;
  const ContactPoint big = r.Make(Vec3::Zero(), Vec3::UnitX(), 50.0, 1000.0, 0);
  EXPECT_NEAR(big.deformation, ContactRecorder::kMaxDeformation, 0.0);
  const ContactPoint pulled = r.Make(Vec3::Zero(), Vec3::UnitX(), -1.0, 1000.0, 0);
  EXPECT_NEAR(pulled.deformation, 0.0, 0.0);
  EXPECT_NEAR(pulled.normal_force, 0.0, 0.0);
}

TEST(ContactRecorder, HoldsBackDropsAndCountsWhatMayBeTheShafts) {
  ContactRecorder r;
  r.SetDelay(2);
  r.Clear();
  ContactPoint out;
  const ContactPoint a = r.Make(Vec3(0.1, 0.0, 0.0), Vec3::UnitX(), 1.0, 1000.0, 0);
  const ContactPoint b = r.Make(Vec3(0.2, 0.0, 0.0), Vec3::UnitX(), 1.0, 1000.0, 0);
  const ContactPoint c = r.Make(Vec3(0.3, 0.0, 0.0), Vec3::UnitX(), 1.0, 1000.0, 0);
  EXPECT_FALSE(r.Hold(a, false, out));
  EXPECT_FALSE(r.Hold(b, false, out));
  ASSERT_TRUE(r.Hold(c, false, out));  // the oldest leaves to make room
  EXPECT_NEAR(out.point.x(), a.point.x(), 0.0);
  EXPECT_EQ(r.held(), 2);
  r.Drop();
  EXPECT_EQ(r.held(), 0);
  EXPECT_TRUE(r.dropped() == 2u);
  EXPECT_FALSE(r.Release(out));
  // A top touch's point goes out at once.
  EXPECT_FALSE(r.Hold(a, true, out));
  ASSERT_TRUE(r.Release(out));
  EXPECT_NEAR(out.point.x(), a.point.x(), 0.0);
  EXPECT_EQ(r.held(), 0);
  r.Clear();
  EXPECT_TRUE(r.dropped() == 0u);
}

}  // namespace
}  // namespace tactus::explore
