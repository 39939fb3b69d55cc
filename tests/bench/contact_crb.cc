#include "tests/bench/contact_crb.h"

namespace tactus::bench {
namespace {

// The measurement (F, T) as a function of the parameters; the point's two parameters
// are tangent offsets at the true normal, then renormalised onto the sphere.
Eigen::VectorXd Measure(CrbModel model, const contact::ToolGeometry& tool, const TrueContact& truth,
                        const Eigen::VectorXd& theta) {
  Vec3 e1, e2;
  TangentBasis(truth.normal, e1, e2);
  const Vec3 n = (truth.normal + theta(0) * e1 + theta(1) * e2).normalized();
  const Vec3 p = tool.tip_centre + tool.tip_radius * n;
  Vec3 f;
  switch (model) {
    case CrbModel::kForceOnlyFrictionless:
    case CrbModel::kFrictionless:
      f = -theta(2) * n;
      break;
    case CrbModel::kFreeForce:
      f = theta.segment<3>(2);
      break;
    case CrbModel::kSliding: {
      const Vec3 t = (truth.slide - truth.slide.dot(n) * n).normalized();
      f = -theta(2) * n - theta(3) * t;
      break;
    }
  }
  if (model == CrbModel::kForceOnlyFrictionless) return f;
  Eigen::VectorXd h(6);
  h << f, p.cross(f);
  return h;
}

}  // namespace

double PointCrbSq(CrbModel model, const contact::ToolGeometry& tool,
                  const contact::WrenchNoise& noise, const TrueContact& truth) {
  const Vec3 true_force = -truth.normal_force * truth.normal - truth.friction_force * truth.slide;
  Eigen::VectorXd theta;
  switch (model) {
    case CrbModel::kForceOnlyFrictionless:
    case CrbModel::kFrictionless:
      theta.resize(3);
      theta << 0.0, 0.0, truth.normal_force;
      break;
    case CrbModel::kFreeForce:
      theta.resize(5);
      theta << 0.0, 0.0, true_force;
      break;
    case CrbModel::kSliding:
      theta.resize(4);
      theta << 0.0, 0.0, truth.normal_force, truth.friction_force;
      break;
  }
  const Eigen::VectorXd h0 = Measure(model, tool, truth, theta);
  Eigen::MatrixXd jacobian(h0.size(), theta.size());
  for (int i = 0; i < theta.size(); ++i) {
    const double step = i < 2 ? 1e-6 : 1e-6 * std::max(1.0, std::abs(theta(i)));
    Eigen::VectorXd plus = theta, minus = theta;
    plus(i) += step;
    minus(i) -= step;
    jacobian.col(i) =
        (Measure(model, tool, truth, plus) - Measure(model, tool, truth, minus)) / (2.0 * step);
  }
  const Eigen::VectorXd weights = noise.Weights().head(h0.size());
  const Eigen::MatrixXd fisher = jacobian.transpose() * weights.asDiagonal() * jacobian;
  const Eigen::MatrixXd covariance = fisher.inverse();
  return tool.tip_radius * tool.tip_radius * (covariance(0, 0) + covariance(1, 1));
}

}  // namespace tactus::bench
