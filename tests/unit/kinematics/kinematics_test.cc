// Forward kinematics, Jacobian and inverse kinematics of the MELFA models.
#include <limits>

#include "common/random.h"
#include "firmware/core/kinematics/forward.h"
#include "firmware/core/kinematics/inverse.h"
#include "tests/support/test.h"

namespace tactus::kinematics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 1e5 poses in optimised builds (host-release); the unoptimised and sanitizer builds, and
// the M7 under QEMU, run the same test on fewer.
#if defined(TACTUS_MINITEST)
constexpr int kRoundTrips = 3000;
#elif defined(NDEBUG)
constexpr int kRoundTrips = 100000;
#else
constexpr int kRoundTrips = 10000;
#endif

JointVector RandomJoints(Random& random, const ArmModel& arm) {
  JointVector q;
  for (int i = 0; i < kJoints; ++i) {
    const Joint& j = arm.joints[static_cast<std::size_t>(i)];
    q(i) = random.Uniform(j.lower, j.upper);
  }
  return q;
}

double RotationError(const Iso3& a, const Iso3& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(ForwardKinematics, ZeroPoseIsTheArmStraightUp) {
  const ArmModel arm = ArmModel::Default();
  const Iso3 flange = Flange(arm, JointVector::Zero());
  EXPECT_LT((flange.translation() - Vec3(-0.050, 0.0, 0.400 + 0.435 + 0.470 + 0.085)).norm(),
            1e-15);
  EXPECT_LT((flange.linear() - Mat3::Identity()).norm(), 1e-15);
}

TEST(ForwardKinematics, HandDerivedPoses) {
  const ArmModel arm = ArmModel::Default();
  // J2 = 90 deg tips the whole arm forward (+x): the upper arm lies along +x at the
  // shoulder's height, the elbow offset (-0.05 along the link's x) now points up.
  JointVector q = JointVector::Zero();
  q(1) = kPi / 2;
  Iso3 flange = Flange(arm, q);
  EXPECT_LT((flange.translation() - Vec3(0.435 + 0.470 + 0.085, 0.0, 0.400 + 0.050)).norm(), 1e-15);
  EXPECT_LT((flange.linear() - Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()).toRotationMatrix()).norm(),
            1e-15);
  // J1 = 90 deg turns the straight-up arm about z: the offset moves from -x to -y.
  q = JointVector::Zero();
  q(0) = kPi / 2;
  flange = Flange(arm, q);
  EXPECT_LT((flange.translation() - Vec3(0.0, -0.050, 1.390)).norm(), 1e-15);
}

TEST(ForwardKinematics, JacobianMatchesFiniteDifferences) {
  const ArmModel arm = ArmModel::Default();
  Random random(21);
  const Vec3 tip(0.0, 0.0, 0.100);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = RandomJoints(random, arm);
    const Eigen::Matrix<double, 6, kJoints> jacobian = Jacobian(arm, q, tip);
    for (int i = 0; i < kJoints; ++i) {
      const double h = 1e-6;
      JointVector plus = q, minus = q;
      plus(i) += h;
      minus(i) -= h;
      const Iso3 fp = Flange(arm, plus), fm = Flange(arm, minus);
      const Vec3 linear = (fp * tip - fm * tip) / (2 * h);
      const Eigen::AngleAxisd turn(fp.linear() * fm.linear().transpose());
      const Vec3 angular = turn.axis() * turn.angle() / (2 * h);
      EXPECT_LT((linear - jacobian.block<3, 1>(0, i)).norm(), 1e-8);
      EXPECT_LT((angular - jacobian.block<3, 1>(3, i)).norm(), 1e-8);
    }
  }
}

TEST(InverseKinematics, RoundTripFindsEveryConfiguration) {
  for (ArmId id : {ArmId::kRv7fl, ArmId::kRv4fr, ArmId::kRv2fr}) {
    const ArmModel arm = ArmModel::Builtin(id);
    Random random(22u + static_cast<std::uint64_t>(id));
    int singular = 0;
    double worst_position = 0.0, worst_rotation = 0.0, worst_joint = 0.0;
    for (int trial = 0; trial < kRoundTrips / 3; ++trial) {
      const JointVector q = RandomJoints(random, arm);
      const Iso3 target = Flange(arm, q);
      const IkSolutions all = SolveAll(arm, target, q);
      ASSERT_GT(all.count, 0);
      if (all.status == Status::kSingular) ++singular;
      ASSERT_TRUE(all.status == Status::kOk || all.status == Status::kSingular);
      double nearest = 1e9;
      for (int k = 0; k < all.count; ++k) {
        const JointVector& s = all.solutions[static_cast<std::size_t>(k)].q;
        ASSERT_TRUE(arm.WithinLimits(s, 1e-12));
        const Iso3 back = Flange(arm, s);
        worst_position =
            std::fmax(worst_position, (back.translation() - target.translation()).norm());
        worst_rotation = std::fmax(worst_rotation, RotationError(back, target));
        nearest = std::fmin(nearest, (s - q).cwiseAbs().maxCoeff());
      }
      // The configuration the pose came from is among the solutions.
      if (all.status == Status::kOk) worst_joint = std::fmax(worst_joint, nearest);
    }
    EXPECT_LT(worst_position, 1e-9);
    EXPECT_LT(worst_rotation, 1e-9);
    EXPECT_LT(worst_joint, 1e-9);
    EXPECT_LT(singular, kRoundTrips / 30);  // margins are narrow: few random poses are singular
  }
}

TEST(InverseKinematics, AllEightBranchesWhenTheLimitsAllowThem) {
  // With every joint free over (-pi, pi], a generic pose has exactly 8 configurations:
  // shoulder front/back x elbow either way x wrist flipped or not.
  ArmModel arm = ArmModel::Default();
  for (Joint& j : arm.joints) {
    j.lower = -kPi;
    j.upper = kPi;
  }
  Random random(23);
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = RandomJoints(random, arm);
    const Iso3 target = Flange(arm, q);
    const IkSolutions all = SolveAll(arm, target, q);
    if (all.status != Status::kOk) continue;  // a rare near-singular pose
    int seen = 0;
    for (int k = 0; k < all.count; ++k) {
      const IkSolution& s = all.solutions[static_cast<std::size_t>(k)];
      seen |= 1 << ((s.configuration.reverse ? 4 : 0) + (s.configuration.elbow_below ? 2 : 0) +
                    (s.configuration.flip ? 1 : 0));
      const Iso3 back = Flange(arm, s.q);
      EXPECT_LT((back.translation() - target.translation()).norm(), 1e-9);
      EXPECT_LT(RotationError(back, target), 1e-9);
    }
    EXPECT_EQ(seen, 0xFF);
    EXPECT_GE(all.count, 8);
  }
}

TEST(InverseKinematics, NearestPicksTheCurrentBranch) {
  const ArmModel arm = ArmModel::Default();
  JointVector q;
  q << -0.8, 0.2, 1.5, -1.0, 0.9, 2.0;
  JointVector current = q;
  current(0) += 0.01;
  current(5) -= 0.02;
  const Result<JointVector> nearest = SolveNearest(arm, Flange(arm, q), current);
  ASSERT_TRUE(nearest.ok());
  EXPECT_LT((nearest.value() - q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(InverseKinematics, NearestIsTheNearestOfEverySolution) {
  // SolveNearest picks per joint among the 2*pi-equivalents instead of listing them; it
  // must agree with the nearest of SolveAll's list, from any current joints.
  for (ArmId id : {ArmId::kRv7fl, ArmId::kRv2fr}) {
    const ArmModel arm = ArmModel::Builtin(id);
    Random random(24u + static_cast<std::uint64_t>(id));
    for (int trial = 0; trial < 300; ++trial) {
      const Iso3 target = Flange(arm, RandomJoints(random, arm));
      const JointVector current = RandomJoints(random, arm);
      const IkSolutions all = SolveAll(arm, target, current);
      const Result<JointVector> nearest = SolveNearest(arm, target, current);
      ASSERT_EQ(nearest.status(), all.status);
      if (all.count == 0) continue;
      double best = 1e9;
      for (int k = 0; k < all.count; ++k) {
        best =
            std::fmin(best, (all.solutions[static_cast<std::size_t>(k)].q - current).squaredNorm());
      }
      EXPECT_NEAR((nearest.value() - current).squaredNorm(), best, 1e-12);
    }
  }
}

TEST(InverseKinematics, UnreachableAndOutOfLimitTargets) {
  const ArmModel arm = ArmModel::Default();
  Iso3 far = Iso3::Identity();
  far.translation() = Vec3(2.0, 0.0, 0.5);
  const Result<JointVector> none = SolveNearest(arm, far, JointVector::Zero());
  EXPECT_EQ(none.status(), Status::kUnreachable);
  EXPECT_TRUE(none.value().allFinite());

  ArmModel tight = arm;
  tight.joints[0].lower = 0.0;
  tight.joints[0].upper = 0.1;
  JointVector q;
  q << 1.0, 0.4, 1.0, 0.3, 0.6, 0.0;
  EXPECT_EQ(SolveAll(tight, Flange(arm, q), q).status, Status::kJointLimit);
}

TEST(InverseKinematics, SingularitiesGiveAStatusNeverANaN) {
  const ArmModel arm = ArmModel::Default();
  // Wrist: J5 = 0 (the zero pose).
  IkSolutions all = SolveAll(arm, Flange(arm, JointVector::Zero()), JointVector::Zero());
  EXPECT_EQ(all.status, Status::kSingular);
  EXPECT_TRUE((all.singularities & kWristSingular) != 0);
  // Shoulder: the wrist centre on J1's axis, with J2 leaning to cancel the elbow offset.
  const double a = 0.435, b = std::hypot(0.050, 0.470), alpha = std::atan2(-0.050, 0.470);
  JointVector q = JointVector::Zero();
  q(1) = std::atan2(-b * std::sin(alpha), a + b * std::cos(alpha));
  q(4) = 0.5;
  all = SolveAll(arm, Flange(arm, q), q);
  EXPECT_TRUE((all.singularities & kShoulderSingular) != 0);
  // Elbow: stretched straight (J3 cancels the offset angle).
  q = JointVector::Zero();
  q(1) = 0.3;
  q(2) = -alpha;
  q(4) = 0.5;
  all = SolveAll(arm, Flange(arm, q), q);
  EXPECT_TRUE((all.singularities & kElbowSingular) != 0);
  for (const JointVector& p : {JointVector(JointVector::Zero()), q}) {
    const IkSolutions s = SolveAll(arm, Flange(arm, p), p);
    ASSERT_GT(s.count, 0);
    for (int k = 0; k < s.count; ++k) {
      const JointVector& v = s.solutions[static_cast<std::size_t>(k)].q;
      ASSERT_TRUE(v.allFinite());
      EXPECT_LT((Flange(arm, v).translation() - Flange(arm, p).translation()).norm(), 1e-9);
    }
  }
}

TEST(InverseKinematics, RejectsBadInput) {
  const ArmModel arm = ArmModel::Default();
  Iso3 bad = Iso3::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(SolveAll(arm, bad, JointVector::Zero()).status, Status::kInvalidArgument);
  ArmModel odd = arm;
  odd.joints[1].axis = Vec3::UnitX();
  EXPECT_EQ(SolveAll(odd, Iso3::Identity(), JointVector::Zero()).status, Status::kInvalidArgument);
}

TEST(ArmModel, BuiltinsValidateAndBadModelsDoNot) {
  for (ArmId id : {ArmId::kRv2fr, ArmId::kRv4fr, ArmId::kRv7fl}) {
    EXPECT_EQ(ArmModel::Builtin(id).Validate(), Status::kOk);
    EXPECT_TRUE(ArmModel::Builtin(id).HasMelfaLayout());
  }
  ArmModel m = ArmModel::Default();
  m.joints[2].axis = Vec3(0.0, 2.0, 0.0);
  EXPECT_EQ(m.Validate(), Status::kInvalidArgument);
  m = ArmModel::Default();
  m.joints[3].lower = m.joints[3].upper;
  EXPECT_EQ(m.Validate(), Status::kInvalidArgument);
}

}  // namespace
}  // namespace tactus::kinematics
