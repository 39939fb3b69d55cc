// Wrench conditioning, tool-gravity calibration and the contact detector.
#include <limits>

#include "firmware/core/contact/contact_detector.h"
#include "firmware/core/contact/gravity_calibration.h"
#include "firmware/core/contact/wrench_conditioner.h"
#include "tests/support/contact_fixtures.h"
#include "tests/support/test.h"

namespace tactus::contact {
namespace {

ToolGravity ExampleTool() {
  ToolGravity g;
  g.mass = 0.180;  // kg: shaft, tip and adapter
  g.mass_moment = g.mass * Vec3(0.002, -0.001, 0.045);
  g.force_offset = Vec3(0.8, -1.2, 3.5);
  g.torque_offset = Vec3(0.020, 0.011, -0.004);
  return g;
}

Vec3 GravityInSensor(double roll, double pitch) {
  const Mat3 r = (Eigen::AngleAxisd(roll, Vec3::UnitX()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()))
                     .toRotationMatrix();
  return r.transpose() * Vec3(0.0, 0.0, -kStandardGravity);
}

Wrench Reading(const ToolGravity& g, const Vec3& gravity) {
  return g.Weight(gravity) + g.Offsets();
}

TEST(WrenchConditioner, RemovesWeightAndBiasAtAnyOrientation) {
  ConditionerConfig config;
  config.gravity = ExampleTool();
  WrenchConditioner conditioner(config);
  const Wrench contact{Vec3(0.3, -0.2, 1.5), Vec3(0.01, 0.02, 0.0)};
  for (int step = -3; step <= 3; ++step) {
    const double roll = 0.5 * step;
    const Vec3 g = GravityInSensor(roll, 0.3 * roll);
    const ConditionedWrench out = conditioner.Update(Reading(config.gravity, g) + contact, g);
    EXPECT_EQ(out.status, Status::kOk);
    EXPECT_LT((out.wrench.AsVector() - contact.AsVector()).norm(), 1e-12);
  }
}

TEST(WrenchConditioner, RezeroTakesTheWindowMeanAsBias) {
  ConditionerConfig config;
  config.gravity = ExampleTool();
  WrenchConditioner conditioner(config);
  const Vec3 g = GravityInSensor(0.2, -0.4);
  const Wrench drift{Vec3(0.05, 0.0, -0.17), Vec3(0.0, 1.2e-3, 0.0)};
  ASSERT_EQ(conditioner.StartRezero(4), Status::kOk);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(conditioner.Update(Reading(config.gravity, g) + drift, g).status, Status::kBusy);
  }
  EXPECT_FALSE(conditioner.rezeroing());
  const ConditionedWrench out = conditioner.Update(Reading(config.gravity, g) + drift, g);
  EXPECT_EQ(out.status, Status::kOk);
  EXPECT_LT(out.wrench.AsVector().norm(), 1e-12);
  EXPECT_EQ(conditioner.StartRezero(0), Status::kInvalidArgument);
}

TEST(WrenchConditioner, FlagsSaturationAndNonFiniteSamples) {
  ConditionerConfig config;
  WrenchConditioner conditioner(config);
  const Vec3 g(0.0, 0.0, -kStandardGravity);
  EXPECT_EQ(conditioner.Update(Wrench{Vec3(0.0, 0.0, 289.0), Vec3::Zero()}, g).status,
            Status::kSaturated);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ConditionedWrench bad = conditioner.Update(Wrench{Vec3(nan, 0.0, 0.0), Vec3::Zero()}, g);
  EXPECT_EQ(bad.status, Status::kNotFinite);
  EXPECT_TRUE(AllFinite(bad.wrench));
  // The filter was not poisoned by the NaN.
  EXPECT_TRUE(AllFinite(conditioner.Update(Wrench{Vec3(0.0, 0.0, 1.0), Vec3::Zero()}, g).wrench));
}

TEST(WrenchConditioner, LowPassConvergesToASteadyInput) {
  ConditionerConfig config;
  config.lowpass_alpha = 0.1;
  WrenchConditioner conditioner(config);
  const Vec3 g(0.0, 0.0, -kStandardGravity);
  static_cast<void>(conditioner.Update(Wrench{}, g));
  Wrench out;
  for (int i = 0; i < 300; ++i)
    out = conditioner.Update(Wrench{Vec3(0, 0, 2.0), Vec3::Zero()}, g).wrench;
  EXPECT_NEAR(out.force.z(), 2.0, 1e-9);
  config.lowpass_alpha = 0.0;
  EXPECT_EQ(config.Validate(), Status::kInvalidArgument);
}

ConditionerConfig WithOutlierCheck() {
  ConditionerConfig config;
  config.outlier_force_n = 8.0;
  config.outlier_torque_nm = 0.8;
  return config;
}

TEST(WrenchConditioner, HoldsBackAOneSampleSpike) {
  WrenchConditioner conditioner(WithOutlierCheck());
  const Vec3 g(0.0, 0.0, -kStandardGravity);
  const Wrench contact{Vec3(1.5, 0.0, 0.2), Vec3(0.0, 0.15, 0.0)};
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(conditioner.Update(contact, g).held);
  const ConditionedWrench spike =
      conditioner.Update(contact + Wrench{Vec3(0.0, 0.0, 40.0), Vec3::Zero()}, g);
  EXPECT_TRUE(spike.held);
  EXPECT_EQ(spike.status, Status::kOk);
  EXPECT_LT((spike.wrench.AsVector() - contact.AsVector()).norm(), 1e-12);
  const ConditionedWrench after = conditioner.Update(contact, g);
  EXPECT_FALSE(after.held);
  EXPECT_LT((after.wrench.AsVector() - contact.AsVector()).norm(), 1e-12);
  // A torque spike alone is held back too.
  EXPECT_TRUE(conditioner.Update(contact + Wrench{Vec3::Zero(), Vec3(1.0, 0.0, 0.0)}, g).held);
  EXPECT_EQ(conditioner.outliers(), 2u);
}

TEST(WrenchConditioner, TakesARealStepOneSampleLate) {
  WrenchConditioner conditioner(WithOutlierCheck());
  const Vec3 g(0.0, 0.0, -kStandardGravity);
  static_cast<void>(conditioner.Update(Wrench{}, g));
  const Wrench step{Vec3(0.0, 0.0, 12.0), Vec3::Zero()};
  const ConditionedWrench first = conditioner.Update(step, g);
  EXPECT_TRUE(first.held);
  EXPECT_EQ(first.wrench.force.z(), 0.0);
  const ConditionedWrench second = conditioner.Update(step, g);
  EXPECT_FALSE(second.held);
  EXPECT_EQ(second.wrench.force.z(), 12.0);
  // Steps at or under the threshold are never held.
  EXPECT_FALSE(conditioner.Update(step + Wrench{Vec3(8.0, 0.0, 0.0), Vec3::Zero()}, g).held);
  EXPECT_EQ(conditioner.outliers(), 1u);
}

TEST(WrenchConditioner, ReportsEachTakenSamplesForceStep) {
  WrenchConditioner conditioner(WithOutlierCheck());
  const Vec3 g(0.0, 0.0, -kStandardGravity);
  const Wrench base{Vec3(1.0, 0.0, 0.0), Vec3::Zero()};
  EXPECT_EQ(conditioner.Update(base, g).force_step, Vec3::Zero());  // nothing before it
  // Against the last sample taken, before the bias and the filter.
  const Wrench moved = base + Wrench{Vec3(0.0, 0.3, 0.4), Vec3(0.01, 0.0, 0.0)};
  EXPECT_LT((conditioner.Update(moved, g).force_step - Vec3(0.0, 0.3, 0.4)).norm(), 1e-12);
  // A held sample reports no step; the one after it is measured against the last taken.
  const ConditionedWrench spike =
      conditioner.Update(moved + Wrench{Vec3(0.0, 0.0, 40.0), Vec3::Zero()}, g);
  EXPECT_TRUE(spike.held);
  EXPECT_EQ(spike.force_step, Vec3::Zero());
  const Vec3 after =
      conditioner.Update(moved + Wrench{Vec3(0.0, 0.0, 2.0), Vec3::Zero()}, g).force_step;
  EXPECT_LT((after - Vec3(0.0, 0.0, 2.0)).norm(), 1e-12);
  EXPECT_NEAR(conditioner.largest_force_step_n(), 2.0, 1e-12);
}

TEST(WrenchConditioner, ASpikeInTheRezeroWindowIsNotCountedInTheBias) {
  ConditionerConfig config = WithOutlierCheck();
  config.gravity = ExampleTool();
  WrenchConditioner conditioner(config);
  const Vec3 g = GravityInSensor(0.1, 0.2);
  const Wrench free = Reading(config.gravity, g);
  static_cast<void>(conditioner.Update(free, g));
  ASSERT_EQ(conditioner.StartRezero(3), Status::kOk);
  EXPECT_EQ(conditioner.Update(free, g).status, Status::kBusy);
  const ConditionedWrench spike =
      conditioner.Update(free + Wrench{Vec3(0.0, 0.0, 40.0), Vec3::Zero()}, g);
  EXPECT_TRUE(spike.held);
  EXPECT_EQ(spike.status, Status::kBusy);
  EXPECT_TRUE(conditioner.rezeroing());  // the held sample did not count towards the window
  EXPECT_EQ(conditioner.Update(free, g).status, Status::kBusy);
  EXPECT_EQ(conditioner.Update(free, g).status, Status::kBusy);
  EXPECT_FALSE(conditioner.rezeroing());
  EXPECT_LT(conditioner.Update(free, g).wrench.AsVector().norm(), 1e-12);
}

TEST(WrenchConditioner, RefusesANegativeOrNonFiniteOutlierThreshold) {
  ConditionerConfig config;
  config.outlier_force_n = -1.0;
  EXPECT_EQ(config.Validate(), Status::kInvalidArgument);
  config.outlier_force_n = 8.0;
  config.outlier_torque_nm = std::numeric_limits<double>::infinity();
  EXPECT_EQ(config.Validate(), Status::kNotFinite);
}

TEST(GravityCalibration, RecoversTheToolFromTwelveNoisyPoses) {
  const ToolGravity truth = ExampleTool();
  // Each pose: the mean of 100 one-sample Mini45 readings.
  WrenchNoise sample = WrenchNoise::Mini45Sample();
  const double averaged = 1.0 / std::sqrt(100.0);
  const WrenchNoise mean_noise{sample.force_sigma * averaged, sample.torque_sigma * averaged};
  Random random(11);
  GravityCalibration calibration;
  for (int i = 0; i < 12; ++i) {
    const Vec3 g = GravityInSensor(-1.4 + 0.25 * i, 1.1 * std::sin(1.7 * i));
    const Wrench reading = testing::AddNoise(random, Reading(truth, g), mean_noise);
    ASSERT_EQ(calibration.AddPose(g, reading, mean_noise), Status::kOk);
  }
  const Result<CalibrationResult> result = calibration.Solve();
  ASSERT_TRUE(result.ok());
  const CalibrationResult& r = result.value();
  const auto sigma = r.StandardErrors();
  EXPECT_LT(std::abs(r.gravity.mass - truth.mass), 0.01 * truth.mass);
  EXPECT_LT((r.gravity.CentreOfMass() - truth.CentreOfMass()).norm(), 1e-3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(r.gravity.force_offset(i) - truth.force_offset(i)), 3.0 * sigma(4 + i));
    EXPECT_LE(std::abs(r.gravity.torque_offset(i) - truth.torque_offset(i)), 3.0 * sigma(7 + i));
  }
  EXPECT_LT(r.condition, 100.0);
  EXPECT_GT(r.chi2_per_dof, 0.2);
  EXPECT_LT(r.chi2_per_dof, 3.0);
}

TEST(GravityCalibration, RefusesTooFewOrIllPosedPoses) {
  const ToolGravity truth = ExampleTool();
  const WrenchNoise noise = WrenchNoise::Mini45Window100ms();
  GravityCalibration calibration;
  const Vec3 g = GravityInSensor(0.3, 0.1);
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(calibration.AddPose(g, Reading(truth, g), noise), Status::kOk);
  EXPECT_EQ(calibration.Solve().status(), Status::kNotEnoughData);
  // Ten poses at one orientation cannot separate the weight from the offsets.
  for (int i = 0; i < 8; ++i)
    ASSERT_EQ(calibration.AddPose(g, Reading(truth, g), noise), Status::kOk);
  EXPECT_EQ(calibration.Solve().status(), Status::kIllPosed);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(calibration.AddPose(Vec3(nan, 0, 0), Reading(truth, g), noise), Status::kNotFinite);
}

TEST(ContactDetector, HysteresisAndDebounce) {
  ContactDetectorConfig config = ContactDetectorConfig::FromNoise(0.02);
  EXPECT_NEAR(config.on_threshold_n, 0.10, 1e-12);
  ASSERT_EQ(config.Validate(), Status::kOk);
  ContactDetector detector(config);
  // Two samples above: not yet (debounce 3); a dip resets the count.
  EXPECT_FALSE(detector.Update(0.2));
  EXPECT_FALSE(detector.Update(0.2));
  EXPECT_FALSE(detector.Update(0.05));
  EXPECT_FALSE(detector.Update(0.2));
  EXPECT_FALSE(detector.Update(0.2));
  EXPECT_TRUE(detector.Update(0.2));
  // Between the thresholds it stays in contact.
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(detector.Update(0.07));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(detector.Update(0.01));
  EXPECT_FALSE(detector.Update(0.01));
  EXPECT_FALSE(detector.Update(std::numeric_limits<double>::quiet_NaN()));
  config.off_threshold_n = config.on_threshold_n;
  EXPECT_EQ(config.Validate(), Status::kInvalidArgument);
}

}  // namespace
}  // namespace tactus::contact
