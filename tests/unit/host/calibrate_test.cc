// Bias and tool-gravity calibration on the simulated rig.
#include "host/calibrate.h"

#include <gtest/gtest.h>

namespace tactus::host {
namespace {

TEST(Calibrate, RecoversTheToolAndTheOffsetsFromTwelvePoses) {
  CalibrateOptions o;
  o.drift = false;  // the sensor's drift is the calibration's largest error (docs/host.md)
  CalibrateResult r;
  ASSERT_EQ(RunCalibration(o, r), "");
  EXPECT_EQ(r.poses_used, 12);
  const auto se = r.fit.StandardErrors();
  EXPECT_NEAR(r.fit.gravity.mass, r.truth.mass, 0.002 * r.truth.mass);
  EXPECT_LT((r.fit.gravity.CentreOfMass() - r.truth.CentreOfMass()).norm(), 0.5e-3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(std::abs(r.fit.gravity.force_offset(k) - r.truth.force_offset(k)), 4.0 * se(4 + k));
    EXPECT_LE(std::abs(r.fit.gravity.torque_offset(k) - r.truth.torque_offset(k)), 4.0 * se(7 + k));
  }
  EXPECT_LT(r.fit.chi2_per_dof, 3.0);
  EXPECT_LT(r.fit.condition, 100.0);
}

TEST(Calibrate, RefusesBadOptions) {
  CalibrateOptions o;
  o.poses = 2;
  CalibrateResult r;
  EXPECT_EQ(RunCalibration(o, r), "poses must be 4 to 200");
}

}  // namespace
}  // namespace tactus::host
