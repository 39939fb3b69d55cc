// The paper's verification on the simulated rig (a short version of `tactus verify`).
#include "host/verify.h"

#include <gtest/gtest.h>

namespace tactus::host {
namespace {

VerifyOptions Short(double friction) {
  VerifyOptions o;
  o.friction = friction;
  o.arc_touches = 3;
  o.hemisphere_arcs = 1;
  o.hemisphere_touches = 5;
  return o;
}

const VerifyFit& Find(const VerifyResult& r, const std::string& set, VerifySolver s) {
  for (const VerifyFit& f : r.fits) {
    if (f.set == set && f.solver == s) return f;
  }
  ADD_FAILURE() << "no fit " << set << " " << VerifySolverName(s);
  return r.fits.front();
}

TEST(Verify, FullWrenchStaysOnTheTouchUnderFrictionWhereThePaperRuleDrifts) {
  VerifyResult r;
  ASSERT_EQ(RunVerify(Short(0.3), r), "");
  const VerifyFit& paper = Find(r, "hemisphere", VerifySolver::kPaper);
  const VerifyFit& wrench = Find(r, "hemisphere", VerifySolver::kWrench);
  EXPECT_GT(paper.points, 20u);
  // The paper's rule points along the force, tilted atan(0.3) off the normal: about
  // 10 mm * 0.29 = 2.9 mm off.
  EXPECT_NEAR(paper.point_error_rms, 2.9e-3, 0.3e-3);
  EXPECT_LT(wrench.point_error_rms, 1.0e-3);
  EXPECT_NEAR(wrench.friction_ratio, 0.3, 0.05);
  // On the modelled sphere, which is the real one here.
  EXPECT_LT(std::abs(wrench.radius_error), 0.05e-3);
  EXPECT_LT(wrench.centre_error, 0.05e-3);
}

TEST(Verify, ATipOffItsModelShowsInTheFit) {
  VerifyOptions o = Short(0.0);
  o.tip_radius_error = 0.2e-3;
  o.tip_centre_error = Vec3(0.0, 0.1e-3, 0.0);
  VerifyResult r;
  ASSERT_EQ(RunVerify(o, r), "");
  const VerifyFit& wrench = Find(r, "hemisphere", VerifySolver::kWrench);
  EXPECT_NEAR(wrench.radius_error, -0.2e-3, 0.01e-3);
  EXPECT_NEAR(wrench.centre_error, 0.1e-3, 0.01e-3);
  VerifyOptions bad;
  bad.friction = 2.0;
  EXPECT_NE(RunVerify(bad, r), "");
}

}  // namespace
}  // namespace tactus::host
