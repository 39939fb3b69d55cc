#include "firmware/core/kinematics/inverse.h"

namespace tactus::kinematics {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// Into (-pi, pi]; the angles here are within a few turns of it, so no fmod.
double WrapToPi(double a) {
  while (a > kPi) a -= kTwoPi;
  while (a <= -kPi) a += kTwoPi;
  return a;
}

// The other of a pair of angles half a turn apart, wrapped.
double HalfTurn(double a) { return a > 0.0 ? a - kPi : a + kPi; }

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

// The branches reaching the flange pose (before the joint limits): `visit(q, configuration)`
// for each of up to 8, with q wrapped to (-pi, pi]. Returns false when the pose is out of
// reach or the input is bad (`status` says which); `singularities` collects the flags.
template <typename Visit>
bool ForEachBranch(const ArmModel& arm, const Iso3& flange, const JointVector& current,
                   const IkOptions& options, std::uint8_t& singularities, Status& status,
                   Visit visit) {
  if (!arm.HasMelfaLayout() || !flange.matrix().allFinite() || !current.allFinite()) {
    status = Status::kInvalidArgument;
    return false;
  }
  const Planar g = PlanarOf(arm);
  const Mat3 r06 = flange.linear();
  const Vec3 wrist = flange.translation() - g.flange_offset * r06.col(2);
  const double rho = std::hypot(wrist.x(), wrist.y());
  const double height = wrist.z() - g.shoulder_height;

  const double d_sq = rho * rho + height * height;
  const double a = g.upper_length, b = g.fore_length;
  const double cos_elbow = (d_sq - a * a - b * b) / (2.0 * a * b);
  if (!(std::abs(cos_elbow) <= 1.0 + 1e-12)) {
    status = Status::kUnreachable;
    return false;
  }
  const double elbow = std::acos(std::fmax(-1.0, std::fmin(1.0, cos_elbow)));

  // Near a singularity the status says so; the angles are still computed exactly, and only
  // a truly degenerate pose (below kDegenerate) takes the free joint from `current`.
  constexpr double kDegenerate = 1e-12;
  if (rho < options.shoulder_margin_m) singularities |= kShoulderSingular;
  if (std::abs(std::sin(elbow)) < options.elbow_margin) singularities |= kElbowSingular;
  // Joint 1 and its half turn share their cosine and sine up to sign, the two elbow
  // branches their atan2 up to sign, and the two wrist branches their angles up to sign and
  // a half turn: each transcendental function is evaluated once per distinct value.
  const double heading = rho < kDegenerate ? current(0) : std::atan2(wrist.y(), wrist.x());
  const double c_heading = rho < kDegenerate ? std::cos(heading) : wrist.x() / rho;
  const double s_heading = rho < kDegenerate ? std::sin(heading) : wrist.y() / rho;
  const double gamma_front = std::atan2(rho, height);
  const double elbow_turn = std::atan2(b * std::sin(elbow), a + b * std::cos(elbow));
  const int elbow_branches = elbow == 0.0 ? 1 : 2;
  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double q1 = shoulder == 0 ? WrapToPi(heading) : HalfTurn(WrapToPi(heading));
    const double c1 = shoulder == 0 ? c_heading : -c_heading;
    const double s1 = shoulder == 0 ? s_heading : -s_heading;
    // r = wrist . (cos q1, sin q1) is +rho in front and -rho behind.
    const double gamma = shoulder == 0 ? gamma_front : std::atan2(-rho, height);
    for (int e = 0; e < elbow_branches; ++e) {
      const double delta = e == 0 ? elbow : -elbow;
      const double theta1 = gamma - (e == 0 ? elbow_turn : -elbow_turn);
      const double q2 = WrapToPi(theta1 - g.upper_angle);
      const double q3 = WrapToPi(delta - g.fore_angle + g.upper_angle);
      // r36 = (Rz(q1) Ry(q2 + q3))^T r06 = Rz(q4) Ry(q5) Rz(q6)
      const double q23 = theta1 + delta - g.fore_angle;
      const double c23 = std::cos(q23), s23 = std::sin(q23);
      Mat3 r03;
      r03 << c1 * c23, -s1, c1 * s23, s1 * c23, c1, s1 * s23, -s23, 0.0, c23;
      const Mat3 r36 = r03.transpose() * r06;
      const double s5 = std::hypot(r36(0, 2), r36(1, 2));
      if (s5 < options.wrist_margin) singularities |= kWristSingular;
      const Configuration arm_branch{shoulder == 1, delta < 0.0, false};
      if (s5 < kDegenerate) {
        // q5 is 0 or pi: only q4 + q6 (or q4 - q6) is fixed; joint 4 stays where it is.
        const double q5 = r36(2, 2) > 0.0 ? 0.0 : kPi;
        const double q4 = current(3);
        const double q6 = r36(2, 2) > 0.0 ? std::atan2(r36(1, 0), r36(0, 0)) - q4
                                          : q4 - std::atan2(-r36(1, 0), -r36(0, 0));
        JointVector q;
        q << q1, q2, q3, WrapToPi(q4), WrapToPi(q5), WrapToPi(q6);
        visit(q, arm_branch);
        continue;
      }
      const double q5 = std::atan2(s5, r36(2, 2));
      const double q4 = std::atan2(r36(1, 2), r36(0, 2));
      const double q6 = std::atan2(r36(2, 1), -r36(2, 0));
      JointVector q;
      q << q1, q2, q3, q4, q5, q6;
      visit(q, arm_branch);
      // The flipped wrist: q5 negated, q4 and q6 half a turn on.
      q << q1, q2, q3, HalfTurn(q4), -q5, HalfTurn(q6);
      visit(q, Configuration{shoulder == 1, delta < 0.0, true});
    }
  }
  status = Status::kOk;
  return true;
}

Status Finish(int count, bool outside_limits, std::uint8_t singularities) {
  if (count == 0) return outside_limits ? Status::kJointLimit : Status::kUnreachable;
  return singularities != kNoSingularity ? Status::kSingular : Status::kOk;
}

}  // namespace

IkSolutions SolveAll(const ArmModel& arm, const Iso3& flange, const JointVector& current,
                     const IkOptions& options) {
  IkSolutions out;
  bool outside_limits = false;
  if (!ForEachBranch(arm, flange, current, options, out.singularities, out.status,
                     [&](const JointVector& q, const Configuration& configuration) {
                       Expand(arm, q, configuration, out, outside_limits);
                     })) {
    return out;
  }
  out.status = Finish(out.count, outside_limits, out.singularities);
  return out;
}

Result<JointVector> SolveNearest(const ArmModel& arm, const Iso3& flange,
                                 const JointVector& current, const IkOptions& options) {
  // Joint-space distance is a sum over joints, so the nearest of a branch's 2*pi-
  // equivalents is the nearest equivalent of each joint: no need to list them (SolveAll's
  // array of up to 96 solutions is most of its cost).
  std::uint8_t singularities = kNoSingularity;
  Status status = Status::kOk;
  bool outside_limits = false;
  int count = 0;
  JointVector best = current;
  double best_distance = 0.0;
  const bool reached = ForEachBranch(arm, flange, current, options, singularities, status,
                                     [&](const JointVector& base, const Configuration&) {
                                       JointVector q;
                                       double distance = 0.0;
                                       for (int i = 0; i < kJoints; ++i) {
                                         const Joint& j = arm.joints[static_cast<std::size_t>(i)];
                                         bool found = false;
                                         double nearest = 0.0, nearest_d = 0.0;
                                         for (int k = -1; k <= 1; ++k) {
                                           const double v = base(i) + k * kTwoPi;
                                           if (v < j.lower - 1e-12 || v > j.upper + 1e-12) continue;
                                           const double d = (v - current(i)) * (v - current(i));
                                           if (!found || d < nearest_d) {
                                             nearest = v;
                                             nearest_d = d;
                                             found = true;
                                           }
                                         }
                                         if (!found) {
                                           outside_limits = true;
                                           return;
                                         }
                                         q(i) = nearest;
                                         distance += nearest_d;
                                       }
                                       if (count == 0 || distance < best_distance) {
                                         best = q;
                                         best_distance = distance;
                                       }
                                       ++count;
                                     });
  if (!reached) return {status, current.allFinite() ? current : JointVector::Zero()};
  status = Finish(count, outside_limits, singularities);
  if (count == 0) return {status, current};
  if (status == Status::kOk) return best;
  return {status, best};
}

}  // namespace tactus::kinematics
