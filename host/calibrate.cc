#include "host/calibrate.h"

#include <algorithm>
#include <cmath>

#include "firmware/core/kinematics/inverse.h"
#include "hal/harness/rig_loop.h"
#include "hal/sim/rig.h"

namespace tactus::host {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::string RunCalibration(const CalibrateOptions& o, CalibrateResult& result) {
  result = CalibrateResult{};
  if (o.poses < 4 || o.poses > 200) return "poses must be 4 to 200";
  if (!(o.settle_s >= 0.0 && o.settle_s <= 60.0 && o.average_s >= 0.01 && o.average_s <= 60.0))
    return "settle 0 to 60 s, average 0.01 to 60 s";
  sim::RigConfig config = harness::RigConfigFor(o.robot, o.seed);
  if (!o.drift) config.sensor.drift_10min.setZero();
  result.truth.mass = config.tool_mass_kg;
  result.truth.mass_moment = config.tool_mass_kg * config.tool_centre_of_mass;
  result.truth.force_offset = config.sensor.bias.head<3>();
  result.truth.torque_offset = config.sensor.bias.tail<3>();

  // The tip centre held at (450, 0, 300) mm, clear of everything; the sensor frame turned.
  const Vec3 tip(0.45, 0.0, 0.30);
  auto sensor_pose = [&](int i) {
    const double yaw = 2.0 * kPi * i / o.poses;
    const double tilt = (i % 3) * (kPi / 6.0);  // 0, 30, 60 degrees from tool-down
    Iso3 s = Iso3::Identity();
    s.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(tilt, Vec3::UnitY()) *
                  Eigen::AngleAxisd(kPi, Vec3::UnitX()))
                     .toRotationMatrix();
    s.translation() = tip - s.linear() * config.tool.tip_centre;
    return s;
  };
  kinematics::JointVector q;
  q << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  const auto first = kinematics::SolveNearest(config.arm.model, sensor_pose(0), q);
  if (!first.ok()) return "the first calibration pose is out of the arm's reach";
  q = first.value();
  sim::Scene scene;  // nothing to touch; the table far below
  sim::Rig rig(config, scene, q);
  const double dt = rig.period_s();
  const contact::WrenchNoise one = contact::WrenchNoise::Mini45Sample();
  contact::GravityCalibration calibration;
  double t = 0.0;
  for (int i = 0; i < o.poses; ++i) {
    const auto target = kinematics::SolveNearest(config.arm.model, sensor_pose(i), q);
    if (!target.ok()) continue;  // out of reach: the next
    // Joint-space move at 0.5 rad/s on the largest joint, one MXT target a cycle.
    const kinematics::JointVector from = q;
    const kinematics::JointVector& to = target.value();
    const double move_s = std::max(0.2, (to - from).cwiseAbs().maxCoeff() / 0.5);
    const double start = t;
    const long steps = static_cast<long>(std::lround((move_s + o.settle_s + o.average_s) / dt));
    Vec6 sum = Vec6::Zero();
    long count = 0;
    for (long k = 0; k < steps; ++k) {
      if (rig.ArmCycleDue()) {
        const double s = std::clamp((t - start) / move_s, 0.0, 1.0);
        const double smooth = s * s * (3.0 - 2.0 * s);
        if (rig.CommandJoints(from + (to - from) * smooth) != Status::kOk) {
          return "the arm refused a calibration move";
        }
      }
      rig.Step();
      t += dt;
      if (t - start > move_s + o.settle_s) {
        sum += rig.sample().raw.AsVector();
        ++count;
      }
    }
    q = to;
    if (count == 0) continue;
    const Vec3 g = rig.WorldFromSensor().linear().transpose() * config.gravity_world;
    const double shrink = 1.0 / std::sqrt(static_cast<double>(count));
    const contact::WrenchNoise mean_noise{one.force_sigma * shrink, one.torque_sigma * shrink};
    if (calibration.AddPose(g, Wrench::FromVector(sum / static_cast<double>(count)), mean_noise) ==
        Status::kOk) {
      ++result.poses_used;
    }
  }
  result.robot_time_s = t;
  const Result<contact::CalibrationResult> fit = calibration.Solve();
  if (!fit.ok()) {
    return std::string("the poses do not determine the tool (") + StatusName(fit.status()) + ")";
  }
  result.fit = fit.value();
  return "";
}

}  // namespace tactus::host
