// The run's parameters (firmware/config/parameters.h): every key declared once with a unit
// and a range, set in its unit and refused out of it, read back as set, and the settings
// turned into the same controller configuration as the robot alone at the defaults.
#include "firmware/config/parameters.h"

#include <cmath>
#include <cstring>

#include "tests/support/test.h"

namespace tactus::config {
namespace {

Settings& Fresh() {
  static Settings s;  // static: a ControllerConfig is large for the M7's test stack
  s = Settings();
  return s;
}

TEST(Parameters, EveryKeyIsNamedOnceInASectionWithHelpAndARange) {
  ASSERT_GT(ParameterCount(), 60u);
  for (std::size_t i = 0; i < ParameterCount(); ++i) {
    const Parameter& p = ParameterAt(i);
    EXPECT_NE(std::strchr(p.name, '.'), nullptr);
    EXPECT_GT(std::strlen(p.help), 5u);
    EXPECT_TRUE(p.size == 1 || p.size == 3 || p.size == 6);
    EXPECT_TRUE(p.scale > 0.0);
    EXPECT_LE(p.lower, p.upper);
    EXPECT_EQ(FindParameter(p.name), &p);  // the first with its name is itself
  }
  EXPECT_EQ(FindParameter("tool.tip_radius"), nullptr);
}

TEST(Parameters, EveryDefaultIsInsideItsRangeAndReadsBackUnchanged) {
  Settings& s = Fresh();
  for (std::size_t i = 0; i < ParameterCount(); ++i) {
    const Parameter& p = ParameterAt(i);
    if (p.type == ParameterType::kText || p.type == ParameterType::kArmModel) continue;
    double v[6] = {};
    GetParameter(p, s, v);
    for (int k = 0; k < p.size; ++k) {
      EXPECT_GE(v[k], p.lower - 1e-9);
      EXPECT_LE(v[k], p.upper + 1e-9);
    }
    EXPECT_EQ(SetParameter(p, v, p.size, s), Status::kOk);
    double back[6] = {};
    GetParameter(p, s, back);
    for (int k = 0; k < p.size; ++k) EXPECT_NEAR(back[k], v[k], 1e-9 * (1.0 + std::fabs(v[k])));
  }
  EXPECT_EQ(s.Validate(), Status::kOk);
}

TEST(Parameters, AKeyIsSetInItsUnitAndRefusedOutsideItsRange) {
  Settings& s = Fresh();
  const Parameter* tip = FindParameter("tool.tip_radius_mm");
  ASSERT_NE(tip, nullptr);
  const double eight = 8.0;
  EXPECT_EQ(SetParameter(*tip, &eight, 1, s), Status::kOk);
  EXPECT_NEAR(s.robot.tool.tip_radius, 0.008, 1e-15);
  const double huge = 80.0;
  EXPECT_EQ(SetParameter(*tip, &huge, 1, s), Status::kInvalidArgument);
  EXPECT_NEAR(s.robot.tool.tip_radius, 0.008, 1e-15);  // unchanged
  const double nan = std::nan("");
  EXPECT_EQ(SetParameter(*tip, &nan, 1, s), Status::kInvalidArgument);
  EXPECT_EQ(SetParameter(*tip, &eight, 3, s), Status::kInvalidArgument);  // one number, not 3

  const Parameter* timeout = FindParameter("limits.ft_timeout_ms");
  ASSERT_NE(timeout, nullptr);
  const double twelve = 12.0, fraction = 2.5;
  EXPECT_EQ(SetParameter(*timeout, &twelve, 1, s), Status::kOk);
  EXPECT_EQ(s.controller.limits.ft_timeout_ns, 12'000'000u);
  EXPECT_EQ(SetParameter(*timeout, &fraction, 1, s), Status::kInvalidArgument);  // integral

  const Parameter* lower = FindParameter("arm.lower_deg");
  ASSERT_NE(lower, nullptr);
  const double limits[6] = {-90, -100, 10, -180, -110, -300};
  EXPECT_EQ(SetParameter(*lower, limits, 6, s), Status::kOk);
  EXPECT_NEAR(s.robot.arm.joints[0].lower, -90.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_NEAR(s.robot.arm.joints[5].lower, -300.0 * 3.14159265358979323846 / 180.0, 1e-15);
}

TEST(Parameters, TheArmModelReplacesTheLinksAndTextsFitTheirBuffers) {
  Settings& s = Fresh();
  const Parameter* model = FindParameter("arm.model");
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(std::strcmp(GetText(*model, s), "rv7fl"), 0);
  EXPECT_EQ(SetText(*model, "rv4fr", s), Status::kOk);
  EXPECT_EQ(std::strcmp(GetText(*model, s), "rv4fr"), 0);
  EXPECT_EQ(
      std::strcmp(s.robot.arm.name, kinematics::ArmModel::Builtin(kinematics::ArmId::kRv4fr).name),
      0);
  EXPECT_EQ(SetText(*model, "rv9", s), Status::kInvalidArgument);
  EXPECT_EQ(std::strcmp(GetText(*model, s), "rv4fr"), 0);

  const Parameter* mxt = FindParameter("devices.mxt");
  ASSERT_NE(mxt, nullptr);
  EXPECT_EQ(SetText(*mxt, "10.0.0.5:10000", s), Status::kOk);
  EXPECT_EQ(std::strcmp(s.devices.mxt, "10.0.0.5:10000"), 0);
  char too_long[kAddressChars + 1];
  std::memset(too_long, 'a', kAddressChars);
  too_long[kAddressChars] = '\0';
  EXPECT_EQ(SetText(*mxt, too_long, s), Status::kInvalidArgument);
  EXPECT_EQ(std::strcmp(s.devices.mxt, "10.0.0.5:10000"), 0);
}

TEST(Parameters, TheDefaultSettingsMakeTheRobotsConfiguration) {
  static Settings s;
  const Vec3 at(0.45, 0.0, 0.0);
  const ControllerConfig a = ControllerConfigFor(s, at);
  const ControllerConfig b = ControllerConfigFor(Robot(), at);
  EXPECT_EQ(a.Validate(), Status::kOk);
  EXPECT_EQ(a.explorer.planes.first_z, b.explorer.planes.first_z);
  EXPECT_EQ(a.explorer.planes.first_z, 0.012);  // the default run's, to the bit
  EXPECT_EQ(a.limits.workspace_upper.z(), 0.60);
  EXPECT_EQ(a.guard.floor_z, b.guard.floor_z);
  EXPECT_EQ(a.conditioner.gravity.mass, 0.060);
}

TEST(Parameters, AValidCalibrationReplacesTheToolsNominalWeight) {
  Settings& s = Fresh();
  s.calibration.tool_mass_kg = 0.075;
  s.calibration.force_offset = Vec3(0.1, 0.2, 0.3);
  ControllerConfig c = ControllerConfigFor(s, Vec3::Zero());
  EXPECT_EQ(c.conditioner.gravity.mass, 0.060);  // not valid: the tool's nominal mass
  s.calibration.valid = true;
  c = ControllerConfigFor(s, Vec3::Zero());
  EXPECT_EQ(c.conditioner.gravity.mass, 0.075);
  EXPECT_NEAR(c.conditioner.gravity.mass_moment.z(), 0.075 * 0.050, 1e-15);
  EXPECT_EQ(c.conditioner.gravity.force_offset.y(), 0.2);
}

// The sensor's noise, drift and range, the contact detector, the solver's gates and the
// friction learner are keys: each reaches the controller's configuration in its unit.
TEST(Parameters, TheContactsAndTheSensorsModelAreKeysThatReachTheController) {
  Settings& s = Fresh();
  const struct {
    const char* key;
    double value;
  } keys[] = {{"contact.on_threshold_n", 0.25}, {"contact.off_threshold_n", 0.1},
              {"contact.debounce_on", 4},       {"contact.chi2_gate", 55.0},
              {"contact.max_iterations", 3},    {"friction.max_ratio", 0.9},
              {"friction.min_samples", 300},    {"filter.outlier_torque_nm", 0.5}};
  for (const auto& k : keys) {
    const Parameter* p = FindParameter(k.key);
    ASSERT_TRUE(p != nullptr) << k.key;
    ASSERT_EQ(SetParameter(*p, &k.value, 1, s), Status::kOk) << k.key;
  }
  const double noise[] = {0.03, 0.03, 0.06};
  ASSERT_EQ(SetParameter(*FindParameter("sensor.noise_force_n"), noise, 3, s), Status::kOk);
  const double drift[] = {2.0, 2.0, 3.0};  // N*mm
  ASSERT_EQ(SetParameter(*FindParameter("sensor.drift_torque_nmm"), drift, 3, s), Status::kOk);
  const double range[] = {500.0, 500.0, 900.0};
  ASSERT_EQ(SetParameter(*FindParameter("sensor.range_force_n"), range, 3, s), Status::kOk);
  const ControllerConfig c = ControllerConfigFor(s, Vec3::Zero());
  ASSERT_EQ(c.Validate(), Status::kOk);
  EXPECT_EQ(c.detector.on_threshold_n, 0.25);
  EXPECT_EQ(c.detector.off_threshold_n, 0.1);
  EXPECT_EQ(c.detector.debounce_on, 4);
  EXPECT_EQ(c.solver.chi2_gate, 55.0);
  EXPECT_EQ(c.solver.max_iterations, 3);
  EXPECT_EQ(c.friction.max_ratio, 0.9);
  EXPECT_EQ(c.friction.min_samples, 300u);
  EXPECT_EQ(c.conditioner.outlier_torque_nm, 0.5);
  EXPECT_EQ(c.solver.noise.force_sigma.z(), 0.06);
  EXPECT_NEAR(c.drift_10min(5), 0.003, 1e-15);
  EXPECT_EQ(c.drift_10min(2), Robot().sensor_drift_10min(2));  // not set: the Mini45's
  EXPECT_EQ(c.solver.range(2), 900.0);
  EXPECT_EQ(c.conditioner.range(2), 900.0);  // the raw reading's saturation: the same range
  // A 16-bit count refuses a fraction and a value past its range, and keeps its value then.
  const double half = 2.5, huge = 70000.0;
  EXPECT_EQ(SetParameter(*FindParameter("contact.debounce_off"), &half, 1, s),
            Status::kInvalidArgument);
  EXPECT_EQ(SetParameter(*FindParameter("contact.debounce_off"), &huge, 1, s),
            Status::kInvalidArgument);
  EXPECT_EQ(s.controller.detector.debounce_off, 5);
  // Thresholds the wrong way round make no valid configuration.
  const double high = 0.3;
  ASSERT_EQ(SetParameter(*FindParameter("contact.off_threshold_n"), &high, 1, s), Status::kOk);
  EXPECT_NE(s.Validate(), Status::kOk);
  EXPECT_EQ(InvalidPart(s), SettingsPart::kDetector);
}

TEST(Parameters, AnInconsistentToolOrWorkspaceIsRefused) {
  Settings& s = Fresh();
  s.robot.tool.shaft_radius = 0.012;  // thicker than the 10 mm tip
  EXPECT_EQ(s.Validate(), Status::kInvalidArgument);
  EXPECT_EQ(InvalidPart(s), SettingsPart::kTool);
  s = Settings();
  s.workspace.height_m = 0.005;  // below its floor
  EXPECT_EQ(s.Validate(), Status::kInvalidArgument);
  EXPECT_EQ(InvalidPart(s), SettingsPart::kWorkspace);
  s = Settings();
  EXPECT_EQ(InvalidPart(s), SettingsPart::kNone);
}

}  // namespace
}  // namespace tactus::config
