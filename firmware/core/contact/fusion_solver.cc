#include "firmware/core/contact/fusion_solver.h"

#include "common/small_linalg.h"
#include "firmware/core/contact/tip_contact_model.h"
#include "firmware/core/contact/wrench_solver.h"

namespace tactus::contact {
namespace {

template <typename Model>
struct Linearisation {
  using State = typename Model::State;
  static constexpr int kDim = State::kDim;
  State state;
  Vec3 e1, e2;
  Vec6 residual;
  typename State::Jacobian jacobian;
  double cost = 0.0;

  bool Evaluate(const Model& model, const ToolGeometry& tool, const Vec6& measured,
                const Vec6& weights) {
    TangentBasis(state.normal, e1, e2);
    Vec6 h;
    if (!model.Evaluate(tool, state, e1, e2, h, jacobian)) return false;
    residual = measured - h;
    cost = residual.cwiseAbs2().dot(weights);
    return std::isfinite(cost);
  }
};

template <typename Model>
ContactEstimate Refine(const SolverConfig& config, const Wrench& wrench, const Model& model,
                       const ContactEstimate& start) {
  using Lin = Linearisation<Model>;
  constexpr int kDim = Lin::kDim;
  using Square = Eigen::Matrix<double, kDim, kDim>;
  using Vector = Eigen::Matrix<double, kDim, 1>;

  const Vec6 measured = wrench.AsVector();
  const Vec6 weights = config.noise.Weights();
  Lin current;
  current.state = model.Init(start.normal, wrench.force);
  if (!current.Evaluate(model, config.tool, measured, weights)) return start;

  double damping = 0.0;  // Gauss-Newton first; Levenberg-Marquardt damping on a bad step
  Square information;
  ContactEstimate estimate = start;
  int iteration = 0;
  for (; iteration < config.max_iterations; ++iteration) {
    const auto weighted = weights.asDiagonal() * current.jacobian;
    information.noalias() = current.jacobian.transpose() * weighted;
    Vector step = weighted.transpose() * current.residual;
    Square damped = information;
    damped.diagonal() *= 1.0 + damping;
    if (!CholeskySolve(damped, step)) break;

    Lin candidate;
    candidate.state.normal =
        (current.state.normal + step(0) * current.e1 + step(1) * current.e2).normalized();
    candidate.state.force_params = current.state.force_params + step.template tail<kDim - 2>();
    if (candidate.Evaluate(model, config.tool, measured, weights) &&
        candidate.cost <= current.cost) {
      current = candidate;
      damping *= 0.1;
      if (step.template head<2>().squaredNorm() < 1e-20) {
        ++iteration;
        break;
      }
    } else {
      damping = damping == 0.0 ? 1e-3 : damping * 10.0;
    }
  }
  // Information at the accepted estimate (the last accepted linearisation).
  information.noalias() = current.jacobian.transpose() * weights.asDiagonal() * current.jacobian;

  estimate.status = Status::kOk;
  estimate.iterations = static_cast<std::uint8_t>(iteration);
  estimate.normal = current.state.normal;
  estimate.point = config.tool.tip_centre + config.tool.tip_radius * estimate.normal;
  SetForceSplit(estimate, model.Force(current.state));
  estimate.residual_chi2 = current.cost;

  const Eigen::Matrix<double, kDim, 2> unit = Eigen::Matrix<double, kDim, 2>::Identity();
  Eigen::Matrix<double, kDim, 2> solved = unit;
  if (CholeskySolve(information, solved)) {
    Eigen::Matrix<double, 3, 2> basis;
    basis << current.e1, current.e2;
    const double r = config.tool.tip_radius;
    SetPointCovariance(estimate, r * r * basis * solved.template topRows<2>() * basis.transpose());
  }
  return estimate;
}

}  // namespace

ContactEstimate SolveFusion(const SolverConfig& config, const Wrench& wrench,
                            const FusionOptions& options) {
  const ContactEstimate start = SolveFullWrench(config, wrench);
  // Bad input and a line that misses the tip are final; a tilt outside the cone may
  // still be noise on the closed form, so the fit decides.
  if (start.status != Status::kOk && start.status != Status::kOutsideFrictionCone) return start;

  ContactEstimate estimate;
  switch (options.friction) {
    case FrictionModel::kFrictionless:
      estimate = Refine(config, wrench, FrictionlessModel{}, start);
      break;
    case FrictionModel::kSlidingDirection: {
      const SlidingModel model{options.tip_velocity};
      Vec3 tangent;
      double length = 0.0;
      estimate = model.Tangent(start.normal, tangent, length)
                     ? Refine(config, wrench, model, start)
                     : Refine(config, wrench, FreeForceModel{}, start);
      break;
    }
    case FrictionModel::kUnknown:
      estimate = Refine(config, wrench, FreeForceModel{}, start);
      break;
  }
  if (estimate.residual_chi2 > config.chi2_gate) {
    estimate.status = Status::kInconsistent;
  } else if (!config.tool.IsReachable(estimate.normal)) {
    estimate.status = Status::kOffTip;
  } else if (estimate.friction_ratio > config.friction_cone_mu) {
    estimate.status = Status::kOutsideFrictionCone;
  }
  return estimate;
}

}  // namespace tactus::contact
