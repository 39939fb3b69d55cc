// Sliding with a learned friction ratio: the known-ratio fit, the learner that teaches
// it, and the drift-widened noise model that weighs the wrench.
#include <cmath>
#include <cstdio>

#include "firmware/core/contact/friction_learner.h"
#include "firmware/core/contact/fusion_solver.h"
#include "tests/support/contact_fixtures.h"
#include "tests/support/test.h"

namespace tactus::contact {
namespace {

using testing::RandomNormalInCap;
using testing::RandomTangent;
using testing::TipContactWrench;

TEST(KnownRatio, RecoversSlidingContactsExactly) {
  const SolverConfig config;
  Random random(11);
  for (int i = 0; i < 100; ++i) {
    const Vec3 n = RandomNormalInCap(random, config.tool.Axis(), -0.3);
    const Vec3 slide = RandomTangent(random, n);
    const double mu = random.Uniform(0.0, 0.6);
    FusionOptions o;
    o.friction = FrictionModel::kSlidingKnownRatio;
    o.tip_velocity = 0.02 * slide - 0.003 * n;  // the normal part (pressing) is ignored
    o.friction_ratio = mu;
    const ContactEstimate e =
        SolveFusion(config, TipContactWrench(config.tool, n, slide, 1.5, mu), o);
    ASSERT_EQ(e.status, Status::kOk);
    EXPECT_LT((e.point - (config.tool.tip_centre + config.tool.tip_radius * n)).norm(), 1e-12);
    EXPECT_NEAR(e.friction_ratio, mu, 1e-9);
    EXPECT_NEAR(e.normal_force, 1.5 / std::sqrt(1.0 + mu * mu), 1e-9);
  }
}

TEST(KnownRatio, StaysOnTheContactWhenTheTorqueHasDrifted) {
  // 1.2 N sliding at mu 0.3 with a 3 mN*m torque offset (the Mini45's drift about 40 s
  // after a re-zeroing, at 2 sigma): the sliding fit takes the friction's size from the
  // torque and moves the point by millimetres; the known ratio keeps it within 0.3 mm.
  SolverConfig config;
  config.noise = config.noise.WithDrift(WrenchNoise::Mini45Drift10Min(), 40.0);
  Random random(12);
  double sliding_max = 0.0, known_max = 0.0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 n = RandomNormalInCap(random, config.tool.Axis(), -0.3);
    const Vec3 slide = RandomTangent(random, n);
    Wrench w = TipContactWrench(config.tool, n, slide, 1.2, 0.3);
    const double a = random.Uniform(0.0, 6.283);
    w.torque += 3e-3 * Vec3(std::cos(a), std::sin(a), 0.0);
    const Vec3 truth = config.tool.tip_centre + config.tool.tip_radius * n;
    FusionOptions o;
    o.friction = FrictionModel::kSlidingDirection;
    o.tip_velocity = slide;
    const ContactEstimate s = SolveFusion(config, w, o);
    o.friction = FrictionModel::kSlidingKnownRatio;
    o.friction_ratio = 0.3;
    const ContactEstimate k = SolveFusion(config, w, o);
    ASSERT_TRUE(k.point.allFinite());
    if (s.ok()) sliding_max = std::fmax(sliding_max, (s.point - truth).norm());
    EXPECT_TRUE(k.ok());
    known_max = std::fmax(known_max, (k.point - truth).norm());
  }
#if !defined(TACTUS_MINITEST)  // the figures docs/contact.md quotes (newlib's printf allocates)
  std::printf("    worst point: sliding fit %.3f mm, known ratio %.3f mm\n", sliding_max * 1e3,
              known_max * 1e3);
#endif
  EXPECT_GT(sliding_max, 1.0e-3);
  EXPECT_LT(known_max, 0.3e-3);
}

TEST(KnownRatio, FallsBackWhenTheVelocityGivesNoTangent) {
  const SolverConfig config;
  const Vec3 n = config.tool.Axis();
  const Wrench w = TipContactWrench(config.tool, n, Vec3::UnitX(), 2.0, 0.0);
  FusionOptions o;
  o.friction = FrictionModel::kSlidingKnownRatio;
  o.tip_velocity = 0.01 * n;  // along the normal: no sliding direction
  o.friction_ratio = 0.3;
  const ContactEstimate e = SolveFusion(config, w, o);
  ASSERT_EQ(e.status, Status::kOk);  // the free-force fit
  EXPECT_LT((e.point - (config.tool.tip_centre + config.tool.tip_radius * n)).norm(), 1e-9);
}

ContactEstimate Fit(double ratio, double normal_force) {
  ContactEstimate e;
  e.status = Status::kOk;
  e.friction_ratio = ratio;
  e.normal_force = normal_force;
  return e;
}

TEST(FrictionLearner, LearnsOnlyFromStrongFitsSoonAfterARezero) {
  FrictionLearnerConfig c;
  c.window_s = 2.0;
  c.min_normal_force_n = 0.8;
  c.min_samples = 10;
  FrictionLearner learner(c);
  learner.Offer(Fit(0.3, 1.5));  // no re-zeroing seen yet
  EXPECT_EQ(learner.samples(), 0u);
  EXPECT_TRUE(learner.learning());
  learner.Rezeroed();
  for (int i = 0; i < 10; ++i) {
    learner.Offer(Fit(i % 2 == 0 ? 0.28 : 0.32, 1.5));
    learner.Offer(Fit(0.9, 0.5));  // too weak
    ContactEstimate bad = Fit(0.1, 1.5);
    bad.status = Status::kInconsistent;
    learner.Offer(bad);
    learner.Advance(0.1);
  }
  EXPECT_EQ(learner.samples(), 10u);
  EXPECT_TRUE(learner.known());
  EXPECT_NEAR(learner.ratio(), 0.30, 1e-12);
  EXPECT_TRUE(learner.learning());  // still inside the window
  learner.Advance(1.5);
  EXPECT_FALSE(learner.learning());
  learner.Offer(Fit(0.6, 1.5));  // outside the window: drifted, not taught
  EXPECT_NEAR(learner.ratio(), 0.30, 1e-12);
}

TEST(FrictionLearner, ForgetsSlowlyOnceItsMemoryIsFull) {
  FrictionLearnerConfig c;
  c.min_samples = 4;
  c.memory = 4;
  FrictionLearner learner(c);
  learner.Rezeroed();
  for (int i = 0; i < 4; ++i) learner.Offer(Fit(0.2, 1.0));
  learner.Offer(Fit(0.6, 1.0));
  EXPECT_NEAR(learner.ratio(), 0.2 + 0.4 / 4.0, 1e-12);
  EXPECT_EQ(learner.samples(), 4u);
}

TEST(FrictionLearner, ConfigRejectsNonsense) {
  FrictionLearnerConfig c;
  EXPECT_TRUE(c.Valid());
  c.window_s = std::nan("");
  EXPECT_FALSE(c.Valid());
  c = FrictionLearnerConfig{};
  c.memory = c.min_samples - 1;
  EXPECT_FALSE(c.Valid());
  c = FrictionLearnerConfig{};
  c.min_samples = 0;
  EXPECT_FALSE(c.Valid());
}

TEST(WrenchNoise, DriftAddsItsVarianceOverTime) {
  const WrenchNoise base = WrenchNoise::Mini45Sample();
  const Vec6 drift = WrenchNoise::Mini45Drift10Min();
  const WrenchNoise now = base.WithDrift(drift, 0.0);
  EXPECT_NEAR(now.torque_sigma.x(), base.torque_sigma.x(), 1e-15);
  const WrenchNoise later = base.WithDrift(drift, 600.0);
  EXPECT_NEAR(later.force_sigma.z(), std::hypot(0.050, 0.172), 1e-12);
  EXPECT_NEAR(later.torque_sigma.y(), std::hypot(0.53e-3, 12e-3), 1e-12);
  const WrenchNoise quarter = base.WithDrift(drift, 150.0);  // sqrt(1/4) of the drift
  EXPECT_NEAR(quarter.torque_sigma.z(), std::hypot(0.50e-3, 6e-3), 1e-12);
  EXPECT_TRUE(base.WithDrift(drift, -5.0).Valid());
}

}  // namespace
}  // namespace tactus::contact
