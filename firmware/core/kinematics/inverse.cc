#include "firmware/core/kinematics/inverse.h"

namespace tactus::kinematics {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

double WrapToPi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a > kPi) a -= kTwoPi;
  if (a <= -kPi) a += kTwoPi;
  return a;
}

Mat3 RotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 RotY(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

// The planar geometry of joints 2-3: both links as (length, angle from their frame's z
// towards its x), in the arm's plane.
struct Planar {
  double shoulder_height, upper_length, upper_angle, fore_length, fore_angle, flange_offset;
};

Planar PlanarOf(const ArmModel& arm) {
  const Vec3 upper = arm.joints[2].origin;
  const Vec3 fore = arm.joints[3].origin + arm.joints[4].origin;
  return {arm.joints[1].origin.z(),         std::hypot(upper.x(), upper.z()),
          std::atan2(upper.x(), upper.z()), std::hypot(fore.x(), fore.z()),
          std::atan2(fore.x(), fore.z()),   arm.joints[5].origin.z()};
}

// Appends q and its 2*pi-equivalents within the limits (joint by joint).
void Expand(const ArmModel& arm, const JointVector& base, const Configuration& configuration,
            IkSolutions& out, bool& outside_limits) {
  double choices[kJoints][3];
  int counts[kJoints];
  for (int i = 0; i < kJoints; ++i) {
    const Joint& j = arm.joints[static_cast<std::size_t>(i)];
    counts[i] = 0;
    for (int k = -1; k <= 1; ++k) {
      const double v = base(i) + k * kTwoPi;
      if (v >= j.lower - 1e-12 && v <= j.upper + 1e-12) choices[i][counts[i]++] = v;
    }
    if (counts[i] == 0) {
      outside_limits = true;
      return;
    }
  }
  int index[kJoints] = {0, 0, 0, 0, 0, 0};
  for (;;) {
    if (out.count >= kMaxIkSolutions) return;
    IkSolution& s = out.solutions[static_cast<std::size_t>(out.count++)];
    for (int i = 0; i < kJoints; ++i) s.q(i) = choices[i][index[i]];
    s.configuration = configuration;
    int i = 0;
    while (i < kJoints && ++index[i] == counts[i]) index[i++] = 0;
    if (i == kJoints) return;
  }
}

}  // namespace

IkSolutions SolveAll(const ArmModel& arm, const Iso3& flange, const JointVector& current,
                     const IkOptions& options) {
  IkSolutions out;
  if (!arm.HasMelfaLayout() || !flange.matrix().allFinite() || !current.allFinite()) {
    out.status = Status::kInvalidArgument;
    return out;
  }
  const Planar g = PlanarOf(arm);
  const Mat3 r06 = flange.linear();
  const Vec3 wrist = flange.translation() - g.flange_offset * r06.col(2);
  const double rho = std::hypot(wrist.x(), wrist.y());
  const double height = wrist.z() - g.shoulder_height;

  const double d_sq = rho * rho + height * height;
  const double a = g.upper_length, b = g.fore_length;
  const double cos_elbow = (d_sq - a * a - b * b) / (2.0 * a * b);
  if (!(std::abs(cos_elbow) <= 1.0 + 1e-12)) return out;  // kUnreachable
  const double elbow = std::acos(std::fmax(-1.0, std::fmin(1.0, cos_elbow)));

  // Near a singularity the status says so; the angles are still computed exactly, and only
  // a truly degenerate pose (below kDegenerate) takes the free joint from `current`.
  constexpr double kDegenerate = 1e-12;
  if (rho < options.shoulder_margin_m) out.singularities |= kShoulderSingular;
  if (std::abs(std::sin(elbow)) < options.elbow_margin) out.singularities |= kElbowSingular;
  const double heading = rho < kDegenerate ? current(0) : std::atan2(wrist.y(), wrist.x());
  const int elbow_branches = elbow == 0.0 ? 1 : 2;
  bool outside_limits = false;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double q1 = WrapToPi(heading + shoulder * kPi);
    const double r = wrist.x() * std::cos(q1) + wrist.y() * std::sin(q1);  // +-rho
    const double gamma = std::atan2(r, height);
    for (int e = 0; e < elbow_branches; ++e) {
      const double delta = e == 0 ? elbow : -elbow;
      const double theta1 = gamma - std::atan2(b * std::sin(delta), a + b * std::cos(delta));
      const double q2 = WrapToPi(theta1 - g.upper_angle);
      const double q3 = WrapToPi(delta - g.fore_angle + g.upper_angle);
      const Mat3 r36 = (RotZ(q1) * RotY(q2 + q3)).transpose() * r06;
      // r36 = Rz(q4) Ry(q5) Rz(q6)
      const double s5 = std::hypot(r36(0, 2), r36(1, 2));
      if (s5 < options.wrist_margin) out.singularities |= kWristSingular;
      const bool degenerate = s5 < kDegenerate;
      for (int w = 0; w < (degenerate ? 1 : 2); ++w) {
        double q4 = 0.0, q5 = 0.0, q6 = 0.0;
        if (degenerate) {
          // q5 is 0 or pi: only q4 + q6 (or q4 - q6) is fixed; joint 4 stays where it is.
          q5 = r36(2, 2) > 0.0 ? 0.0 : kPi;
          q4 = current(3);
          q6 = r36(2, 2) > 0.0 ? std::atan2(r36(1, 0), r36(0, 0)) - q4
                               : q4 - std::atan2(-r36(1, 0), -r36(0, 0));
        } else {
          const double sign = w == 0 ? 1.0 : -1.0;
          q5 = std::atan2(sign * s5, r36(2, 2));
          q4 = std::atan2(sign * r36(1, 2), sign * r36(0, 2));
          q6 = std::atan2(sign * r36(2, 1), -sign * r36(2, 0));
        }
        JointVector q;
        q << q1, q2, q3, WrapToPi(q4), WrapToPi(q5), WrapToPi(q6);
        const Configuration configuration{shoulder == 1, delta < 0.0, q5 < 0.0};
        Expand(arm, q, configuration, out, outside_limits);
      }
    }
  }
  if (out.count == 0) {
    out.status = outside_limits ? Status::kJointLimit : Status::kUnreachable;
  } else {
    out.status = out.singularities != kNoSingularity ? Status::kSingular : Status::kOk;
  }
  return out;
}

Result<JointVector> SolveNearest(const ArmModel& arm, const Iso3& flange,
                                 const JointVector& current, const IkOptions& options) {
  const IkSolutions all = SolveAll(arm, flange, current, options);
  if (all.count == 0) return {all.status, current.allFinite() ? current : JointVector::Zero()};
  int best = 0;
  double best_distance = (all.solutions[0].q - current).squaredNorm();
  for (int i = 1; i < all.count; ++i) {
    const double d = (all.solutions[static_cast<std::size_t>(i)].q - current).squaredNorm();
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  const JointVector& q = all.solutions[static_cast<std::size_t>(best)].q;
  if (all.status == Status::kOk) return q;
  return {all.status, q};
}

}  // namespace tactus::kinematics
