// The three contact solvers against exact synthetic wrenches, and bad input.
#include <limits>

#include "firmware/core/contact/fusion_solver.h"
#include "firmware/core/contact/paper_rule.h"
#include "firmware/core/contact/wrench_solver.h"
#include "tests/support/contact_fixtures.h"
#include "tests/support/test.h"

namespace tactus::contact {
namespace {

using testing::RandomNormalInCap;
using testing::RandomTangent;
using testing::TipContactWrench;

constexpr double kNoiseFreeTolerance = 1e-12;  // m: 1e-9 mm

SolverConfig DefaultConfig() { return SolverConfig{}; }

TEST(PaperRule, RecoversFrictionlessContactsExactly) {
  const SolverConfig config = DefaultConfig();
  Random random(1);
  for (int i = 0; i < 200; ++i) {
    const Vec3 n = RandomNormalInCap(random, config.tool.Axis(), -0.3);
    const Wrench w = TipContactWrench(config.tool, n, RandomTangent(random, n), 2.0, 0.0);
    const ContactEstimate e = SolvePaperRule(config, w);
    ASSERT_EQ(e.status, Status::kOk);
    EXPECT_LT((e.point - (config.tool.tip_centre + config.tool.tip_radius * n)).norm(),
              kNoiseFreeTolerance);
    EXPECT_NEAR(e.normal_force, 2.0, 1e-12);
    EXPECT_NEAR(e.friction_ratio, 0.0, 1e-12);
  }
}

TEST(PaperRule, ShowsItsFrictionBias) {
  // Under sliding friction mu the force tilts by atan(mu): the rule's point slides
  // R * atan(mu) along the surface, 2.9 mm for R = 10 mm and mu = 0.3.
  const SolverConfig config = DefaultConfig();
  Random random(2);
  const double mu = 0.3;
  const double expected = config.tool.tip_radius * 2.0 * std::sin(std::atan(mu) / 2.0);  // chord
  for (int i = 0; i < 100; ++i) {
    const Vec3 n = RandomNormalInCap(random, config.tool.Axis(), -0.3);
    const Wrench w = TipContactWrench(config.tool, n, RandomTangent(random, n), 2.0, mu);
    const ContactEstimate e = SolvePaperRule(config, w);
    ASSERT_EQ(e.status, Status::kOk);
    const double error = (e.point - (config.tool.tip_centre + config.tool.tip_radius * n)).norm();
    EXPECT_NEAR(error, expected, 1e-12);
  }
  EXPECT_NEAR(expected, 2.9e-3, 0.05e-3);
}

TEST(FullWrench, RecoversContactsWithFrictionExactly) {
  const SolverConfig config = DefaultConfig();
  Random random(3);
  for (int i = 0; i < 200; ++i) {
    const Vec3 n = RandomNormalInCap(random, config.tool.Axis(), -0.3);
    const double mu = random.Uniform(0.0, 0.6);
    const Wrench w = TipContactWrench(config.tool, n, RandomTangent(random, n), 2.0, mu);
    const ContactEstimate e = SolveFullWrench(config, w);
    ASSERT_EQ(e.status, Status::kOk);
    EXPECT_LT((e.point - (config.tool.tip_centre + config.tool.tip_radius * n)).norm(),
              kNoiseFreeTolerance);
    EXPECT_NEAR(e.friction_ratio, mu, 1e-9);
    EXPECT_GT(e.point_sigma, 0.0);
  }
}

TEST(FullWrench, FlagsShaftContactsAsOffTip) {
  const SolverConfig config = DefaultConfig();
  Random random(4);
  const double junction = config.tool.tip_centre.norm() - config.tool.tip_radius;
  int flagged = 0;
  const int trials = 400;
  for (int i = 0; i < trials; ++i) {
    const double height = random.Uniform(0.01, junction - 0.001);
    const Wrench w = testing::ShaftContactWrench(config.tool, height, random.Uniform(0.0, 6.283),
                                                 random.Uniform(0.5, 5.0), random.Uniform(0.0, 0.3),
                                                 RandomTangent(random, config.tool.Axis()));
    const ContactEstimate e = SolveFullWrench(config, w);
    EXPECT_NE(e.status, Status::kOk);  // never a tip contact
    if (e.status == Status::kOffTip) ++flagged;
  }
  EXPECT_GE(flagged, trials * 99 / 100);
}

TEST(FullWrench, FlagsForcesOutsideTheFrictionCone) {
  SolverConfig config = DefaultConfig();
  config.friction_cone_mu = 0.5;
  const Vec3 n = config.tool.Axis();
  const Wrench w = TipContactWrench(config.tool, n, Vec3::UnitX(), 2.0, 0.9);
  const ContactEstimate e = SolveFullWrench(config, w);
  EXPECT_EQ(e.status, Status::kOutsideFrictionCone);
  EXPECT_NEAR(e.friction_ratio, 0.9, 1e-9);
}

TEST(Fusion, RecoversContactsExactlyUnderEveryFrictionModel) {
  const SolverConfig config = DefaultConfig();
  Random random(5);
  for (int i = 0; i < 100; ++i) {
    const Vec3 n = RandomNormalInCap(random, config.tool.Axis(), -0.3);
    const Vec3 slide = RandomTangent(random, n);
    const Vec3 true_point = config.tool.tip_centre + config.tool.tip_radius * n;

    const Wrench with_friction = TipContactWrench(config.tool, n, slide, 2.0, 0.3);
    const ContactEstimate unknown = SolveFusion(config, with_friction);
    ASSERT_EQ(unknown.status, Status::kOk);
    EXPECT_LT((unknown.point - true_point).norm(), kNoiseFreeTolerance);

    FusionOptions sliding;
    sliding.friction = FrictionModel::kSlidingDirection;
    sliding.tip_velocity = 0.01 * slide + 0.002 * n;  // any normal part is ignored
    const ContactEstimate told = SolveFusion(config, with_friction, sliding);
    ASSERT_EQ(told.status, Status::kOk);
    EXPECT_LT((told.point - true_point).norm(), kNoiseFreeTolerance);
    EXPECT_NEAR(told.friction_ratio, 0.3, 1e-9);

    FusionOptions frictionless;
    frictionless.friction = FrictionModel::kFrictionless;
    const ContactEstimate normal_only =
        SolveFusion(config, TipContactWrench(config.tool, n, slide, 2.0, 0.0), frictionless);
    ASSERT_EQ(normal_only.status, Status::kOk);
    EXPECT_LT((normal_only.point - true_point).norm(), kNoiseFreeTolerance);
  }
}

TEST(Fusion, BeatsTheClosedFormUnderNoise) {
  const SolverConfig config = DefaultConfig();  // one-sample Mini45 noise
  Random random(6);
  double wrench_sq = 0.0, fusion_sq = 0.0;
  int flagged = 0;
  const int trials = 300;
  for (int i = 0; i < trials; ++i) {
    const Vec3 n = RandomNormalInCap(random, config.tool.Axis(), -0.3);
    const Vec3 slide = RandomTangent(random, n);
    const Vec3 truth = config.tool.tip_centre + config.tool.tip_radius * n;
    const Wrench w =
        testing::AddNoise(random, TipContactWrench(config.tool, n, slide, 2.0, 0.3), config.noise);
    const ContactEstimate closed = SolveFullWrench(config, w);
    FusionOptions told;
    told.friction = FrictionModel::kSlidingDirection;
    told.tip_velocity = slide;
    const ContactEstimate fused = SolveFusion(config, w, told);
    // One-sample noise can tilt a 0.3 friction past the 0.8 cone: rare (4 in 20,000).
    if (!fused.ok() || !closed.ok()) {
      ++flagged;
      continue;
    }
    wrench_sq += (closed.point - truth).squaredNorm();
    fusion_sq += (fused.point - truth).squaredNorm();
  }
  EXPECT_LE(flagged, 3);
  // Sphere constraint and known sliding direction: well under half the closed form's error.
  EXPECT_LT(std::sqrt(fusion_sq / trials), 0.5 * std::sqrt(wrench_sq / trials));
}

TEST(Fusion, FlagsShaftContacts) {
  const SolverConfig config = DefaultConfig();
  Random random(7);
  const double junction = config.tool.tip_centre.norm() - config.tool.tip_radius;
  for (int i = 0; i < 200; ++i) {
    const Wrench w = testing::AddNoise(
        random,
        testing::ShaftContactWrench(config.tool, random.Uniform(0.01, junction - 0.001),
                                    random.Uniform(0.0, 6.283), 2.0, 0.2, Vec3::UnitX()),
        config.noise);
    EXPECT_NE(SolveFusion(config, w).status, Status::kOk);
  }
}

TEST(Solvers, RejectBadInputWithAStatusAndFiniteOutput) {
  const SolverConfig config = DefaultConfig();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    Wrench wrench;
    Status expected;
  };
  const Case cases[] = {
      {Wrench{}, Status::kForceTooSmall},
      {Wrench{Vec3(0.0, 0.0, 1e-6), Vec3::Zero()}, Status::kForceTooSmall},
      {Wrench{Vec3(nan, 0.0, 1.0), Vec3::Zero()}, Status::kNotFinite},
      {Wrench{Vec3(0.0, 0.0, 1.0), Vec3(0.0, inf, 0.0)}, Status::kNotFinite},
      {Wrench{Vec3(0.0, 0.0, 400.0), Vec3::Zero()}, Status::kSaturated},
      {Wrench{Vec3(0.0, 0.0, 1.0), Vec3(6.0, 0.0, 0.0)}, Status::kSaturated},
  };
  for (const Case& c : cases) {
    const ContactEstimate estimates[] = {SolvePaperRule(config, c.wrench),
                                         SolveFullWrench(config, c.wrench),
                                         SolveFusion(config, c.wrench)};
    for (const ContactEstimate& e : estimates) {
      EXPECT_EQ(e.status, c.expected);
      EXPECT_TRUE(e.point.allFinite());
      EXPECT_TRUE(e.normal.allFinite());
      EXPECT_TRUE(std::isfinite(e.friction_ratio));
    }
  }
}

TEST(Solvers, RefuseAPointUnderTheShaft) {
  // A force whose line enters the sphere only where the shaft covers it.
  const SolverConfig config = DefaultConfig();
  const Vec3 n = -config.tool.Axis();
  const Wrench w = TipContactWrench(config.tool, n, Vec3::UnitX(), 2.0, 0.0);
  EXPECT_EQ(SolvePaperRule(config, w).status, Status::kOffTip);
  EXPECT_EQ(SolveFullWrench(config, w).status, Status::kOffTip);
}

TEST(ToolGeometry, ThePapersSphereToFlangeChain) {
  // T_H1: the sensor mounted 40 mm out along the flange's z, turned 90 deg about it.
  ToolGeometry tool;
  tool.flange_from_sensor = Iso3::Identity();
  tool.flange_from_sensor.translate(Vec3(0.0, 0.0, 0.040));
  tool.flange_from_sensor.rotate(Eigen::AngleAxisd(1.5707963267948966, Vec3::UnitZ()));
  EXPECT_LT((tool.TipCentreInFlange() - Vec3(0.0, 0.0, 0.140)).norm(), 1e-15);
  tool.tip_centre = Vec3(0.010, 0.0, 0.100);  // an offset tip turns with the sensor
  EXPECT_LT((tool.TipCentreInFlange() - Vec3(0.0, 0.010, 0.140)).norm(), 1e-15);
}

TEST(SolverConfig, ValidatesItsFields) {
  SolverConfig config;
  EXPECT_EQ(config.Validate(), Status::kOk);
  config.tool.shaft_radius = config.tool.tip_radius;
  EXPECT_EQ(config.Validate(), Status::kInvalidArgument);
  config = SolverConfig{};
  config.tool.tip_radius = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(config.Validate(), Status::kNotFinite);
  config = SolverConfig{};
  config.max_iterations = 0;
  EXPECT_EQ(config.Validate(), Status::kInvalidArgument);
}

}  // namespace
}  // namespace tactus::contact
