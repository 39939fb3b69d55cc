// The wrist along a lean carried round a circle (docs/motion.md, "The wrist near upright"): the
// default robot's inverse kinematics of the full pose (Controller::JointsForPose), the tip on a
// circle round the object's place, the shaft leaning out from its centre by each lean, the
// nearest solution followed in steps of 0.5 degrees of azimuth. Prints, per lean, J5 with the
// tool upright, the largest joint step between neighbouring azimuths (a jump of about pi is the
// wrist turning over: J4 at its limit, or the singularity passed) and where it is, and the
// range J4 sweeps.
//
//   wrist_reach [--x MM] [--y MM] [--z MM] [--radius MM]   (defaults 450 0 50 50)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "firmware/config/robot.h"
#include "firmware/core/controller.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

bool Number(const char* text, double& v) {
  char* end = nullptr;
  v = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(v);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tactus;
  double x = 450.0, y = 0.0, z = 50.0, radius = 50.0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    double* target = arg == "--x"        ? &x
                     : arg == "--y"      ? &y
                     : arg == "--z"      ? &z
                     : arg == "--radius" ? &radius
                                         : nullptr;
    if (target == nullptr || i + 1 >= argc || !Number(argv[++i], *target) ||
        (target == &radius && !(radius > 0.0))) {
      std::fprintf(stderr, "usage: wrist_reach [--x MM] [--y MM] [--z MM] [--radius MM > 0]\n");
      return 2;
    }
  }
  const Vec3 centre(x * 1e-3, y * 1e-3, z * 1e-3);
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
