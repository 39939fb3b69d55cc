// The wrist along a lean carried round a circle (docs/motion.md, "The wrist near upright"): the
// default robot's inverse kinematics of the full pose (Controller::JointsForPose), the tip on a
// circle round the object's place, the shaft leaning out from its centre by each lean, the
// nearest solution followed in steps of 0.5 degrees of azimuth. Prints, per lean, J5 with the
// tool upright, the largest joint step between neighbouring azimuths (a jump of about pi is the
// wrist turning over: J4 at its limit, or the singularity passed) and where it is, and the
// range J4 sweeps.
//
// --plan LEAN_DEG: instead, the wrist's plan for leaned planes (firmware/core/explore/lean.h)
// from a run's first approach: two leaned planes 15 mm apart (each the way there and a follow
// once round at 45 mm), then upright again; every leg cut into arm cycles at 25 mm/s and
// 0.5 rad/s of tilt. Prints J4, J5, J6 at each waypoint and the largest joint step in a cycle
// (the arm allows max_joint_speed x 3.5 ms).
//
//   wrist_reach [--x MM] [--y MM] [--z MM] [--radius MM] [--plan LEAN_DEG]
//   (defaults 450 0 50 50)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "firmware/config/robot.h"
#include "firmware/core/controller.h"
#include "firmware/core/explore/lean.h"
#include "tests/support/arm_legs.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

bool Number(const char* text, double& v) {
  char* end = nullptr;
  v = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(v);
}

void PrintJoints(const char* what, const tactus::JointVector& q, double worst) {
  std::printf("%s,%.1f,%.1f,%.1f,%.4f\n", what, q(3) * 180.0 / kPi, q(4) * 180.0 / kPi,
              q(5) * 180.0 / kPi, worst);
}

int Plan(const tactus::Vec3& centre, double lean_deg) {
  using namespace tactus;
  static Controller c;
  const config::Robot robot;
  if (c.Configure(config::ControllerConfigFor(robot, Vec3(centre.x(), centre.y(), 0.0))) !=
      Status::kOk)
    return 1;
  explore::Lean lean;
  explore::LeanConfig lc;
  lc.lean = lean_deg * kPi / 180.0;
  const kinematics::ArmModel& arm = c.config().arm;
  lc.wrist_limits << arm.joints[3].lower, arm.joints[3].upper, arm.joints[5].lower,
      arm.joints[5].upper;
  if (lean.Configure(lc) != Status::kOk) {
    std::fprintf(stderr, "wrist_reach: --plan wants a lean from 0 to 60 degrees\n");
    return 2;
  }
  const Eigen::Vector2d xy = centre.head<2>();
  if (xy.norm() < 0.1) {
    std::fprintf(stderr, "wrist_reach: --plan wants the object at least 100 mm from the base\n");
    return 2;
  }
  const Eigen::Vector2d to_base = -xy / xy.norm();
  Vec3 at(xy.x() + 0.09 * to_base.x(), xy.y() + 0.09 * to_base.y(), 0.30);
  Vec3 tilt = Vec3::Zero();
  JointVector seed;
  seed << std::atan2(at.y(), at.x()), 0.3, 1.8, 0.0, 1.0, 0.0;
  JointVector q = c.JointsForTip(at, seed).value();
  std::printf("waypoint,j4_deg,j5_deg,j6_deg,largest_step_rad\n");
  const double z0 = 0.012;
  PrintJoints("first approach", q,
              testing::ArmLeg(c, q, at, tilt, {Vec3(at.x(), at.y(), z0), Vec3::Zero(), 0.0}));
  explore::Lean::Ways ways;
  double largest = 0.0;
  for (int plane = 0; plane < 2; ++plane) {
    const double z = z0 + 0.015 * plane;
    const int n = lean.ToLeanedPlane(at, xy, z, 0.045, {q(3), q(5)}, ways);
    for (int i = 0; i < n; ++i) {
      const double worst = testing::ArmLeg(c, q, at, tilt, ways[static_cast<std::size_t>(i)]);
      largest = std::fmax(largest, worst);
      char what[48];
      std::snprintf(what, sizeof what, "plane %d way %d", plane + 1, i + 1);
      PrintJoints(what, q, worst);
    }
    // Once round and more from where the way ended, in the follow's sense, the lean with the
    // tip.
    const double start = std::atan2(at.y() - xy.y(), at.x() - xy.x());
    double worst = 0.0;
    for (int k = 1; k <= 720; ++k) {
      const double a = start + lean.sense() * k * (2.0 * kPi + 0.3) / 720.0;
      const Vec3 tip(xy.x() + 0.045 * std::cos(a), xy.y() + 0.045 * std::sin(a), z);
      lean.Track(tip, xy, {q(3), q(5)});
      worst = std::fmax(worst, testing::ArmLeg(c, q, at, tilt, {tip, lean.tilt(), lean.azimuth()}));
    }
    largest = std::fmax(largest, worst);
    char what[48];
    std::snprintf(what, sizeof what, "plane %d followed", plane + 1);
    PrintJoints(what, q, worst);
  }
  const int n = lean.ToUpright(at, xy, ways);
  for (int i = 0; i < n; ++i) {
    const double worst = testing::ArmLeg(c, q, at, tilt, ways[static_cast<std::size_t>(i)]);
    largest = std::fmax(largest, worst);
    char what[48];
    std::snprintf(what, sizeof what, "upright way %d", i + 1);
    PrintJoints(what, q, worst);
  }
  std::printf("largest step %.4f rad a cycle, allowed %.4f\n", largest,
              robot.max_joint_speed.minCoeff() * 0.0035);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tactus;
  double x = 450.0, y = 0.0, z = 50.0, radius = 50.0, plan = -1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    double* target = arg == "--x"        ? &x
                     : arg == "--y"      ? &y
                     : arg == "--z"      ? &z
                     : arg == "--radius" ? &radius
                     : arg == "--plan"   ? &plan
                                         : nullptr;
    if (target == nullptr || i + 1 >= argc || !Number(argv[++i], *target) ||
        (target == &radius && !(radius > 0.0))) {
      std::fprintf(stderr,
                   "usage: wrist_reach [--x MM] [--y MM] [--z MM] [--radius MM > 0] "
                   "[--plan LEAN_DEG]\n");
      return 2;
    }
  }
  const Vec3 centre(x * 1e-3, y * 1e-3, z * 1e-3);
  if (plan >= 0.0) return Plan(centre, plan);
  Controller controller;
  if (controller.Configure(config::ControllerConfigFor(
          config::Robot(), Vec3(centre.x(), centre.y(), 0.0))) != Status::kOk) {
    std::fprintf(stderr, "wrist_reach: the default robot's configuration does not validate\n");
    return 1;
  }
  JointVector seed;
  seed << 0.0, 0.3, 1.8, 0.0, 1.0, 0.0;
  std::printf("lean_deg,j5_upright_deg,largest_step_rad,at_azimuth_deg,j4_min_deg,j4_max_deg\n");
  for (const double lean_deg : {0.0, 15.0, 30.0, 45.0, 60.0}) {
    JointVector near = seed;
    double largest = 0.0, at = 0.0, j4_min = 1e9, j4_max = -1e9, j5_upright = 0.0;
    bool reached = true;
    for (int k = 0; k <= 720; ++k) {
      const double az = k * kPi / 360.0;
      const Vec3 out(std::cos(az), std::sin(az), 0.0);
      const Vec3 tip = centre + radius * 1e-3 * out;
      if (k == 0) {
        const Result<JointVector> upright = controller.JointsForPose(tip, Vec3::Zero(), near);
        if (upright.ok()) j5_upright = upright.value()(4) * 180.0 / kPi;
      }
      const Vec3 tilt = lean_deg * kPi / 180.0 * Vec3::UnitZ().cross(out);
      const Result<JointVector> q = controller.JointsForPose(tip, tilt, near);
      if (!q.ok() && q.status() != Status::kSingular) {
        std::printf("%.0f: no solution at azimuth %.1f deg (%s)\n", lean_deg, az * 180.0 / kPi,
                    StatusName(q.status()));
        reached = false;
        break;
      }
      const double step = (q.value() - near).cwiseAbs().maxCoeff();
      if (k > 0 && step > largest) {
        largest = step;
        at = az * 180.0 / kPi;
      }
      j4_min = std::fmin(j4_min, q.value()(3) * 180.0 / kPi);
      j4_max = std::fmax(j4_max, q.value()(3) * 180.0 / kPi);
      near = q.value();
    }
    if (reached) {
      std::printf("%.0f,%.1f,%.3f,%.1f,%.1f,%.1f\n", lean_deg, j5_upright, largest, at, j4_min,
                  j4_max);
    }
  }
  return 0;
}
