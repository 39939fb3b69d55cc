#include "firmware/core/contact/fusion_solver.h"

#include "firmware/core/contact/projected_fit.h"
#include "firmware/core/contact/wrench_solver.h"

namespace tactus::contact {
namespace {

// A step below this (rad on the tip's surface: 1e-7 rad is 1 nm at R = 10 mm) ends the
// iteration early.
constexpr double kStepToleranceSq = 1e-14;

// Refines the closed-form estimate in place; false (estimate untouched) when the model
// is undefined at the start.
template <typename Model>
bool Refine(const SolverConfig& config, const Wrench& wrench, const Model& model,
            ContactEstimate& estimate) {
  const Vec6 measured = wrench.AsVector();
  const Vec6 weights = config.noise.Weights();
  ProjectedFit<Model> fit[2];
  int current = 0;
  if (!fit[0].Linearise(model, config.tool, estimate.normal, measured, weights)) return false;

  double damping = 0.0;  // Gauss-Newton first; Levenberg-Marquardt damping on a bad step
  int iteration = 0;
  bool have_covariance = false;
  Mat3 covariance;
  while (iteration < config.max_iterations) {
    ++iteration;
    const ProjectedFit<Model>& now = fit[current];
    ProjectedFit<Model>& next = fit[1 - current];
    const double a = now.schur(0, 0) * (1.0 + damping);
    const double d = now.schur(1, 1) * (1.0 + damping);
    const double b = now.schur(0, 1);
    const double det = a * d - b * b;
    if (!(det > 0.0)) break;
    const double step0 = (d * now.gradient(0) - b * now.gradient(1)) / det;
    const double step1 = (a * now.gradient(1) - b * now.gradient(0)) / det;
    const Vec3 normal = (now.normal + step0 * now.e1 + step1 * now.e2).normalized();
    const bool last = iteration == config.max_iterations;
    const bool evaluated = last ? next.CostOnly(model, config.tool, normal, measured, weights)
                                : next.Linearise(model, config.tool, normal, measured, weights);
    if (evaluated && next.cost <= now.cost) {
      if (last) {
        covariance = now.PointCovariance(config.tool.tip_radius);
        have_covariance = true;
      }
      current = 1 - current;
      damping *= 0.1;
      if (step0 * step0 + step1 * step1 < kStepToleranceSq) break;
    } else {
      damping = damping == 0.0 ? 1e-3 : damping * 10.0;
    }
  }
  const ProjectedFit<Model>& best = fit[current];

  estimate.status = Status::kOk;
  estimate.iterations = static_cast<std::uint8_t>(iteration);
  estimate.normal = best.normal;
  estimate.point = config.tool.tip_centre + config.tool.tip_radius * best.normal;
  SetForceSplit(estimate, best.force);
  estimate.residual_chi2 = best.cost;
  SetPointCovariance(estimate,
                     have_covariance ? covariance : best.PointCovariance(config.tool.tip_radius));
  return true;
}

// With f = -lambda n - tau t and t in span(v, n), the normal lies in the plane spanned by
// the force and the sliding velocity. Moving the closed-form normal into that plane
// starts the sliding fit in the right basin: from the closed form alone about 1.5 % of
// one-sample fits at 2 N stalled in a false minimum (docs/contact.md).
void StartInSlidingPlane(const Vec3& force, const Vec3& velocity, ContactEstimate& estimate) {
  const Vec3 across = force.cross(velocity);
  const double across_norm = across.norm();
  if (!(across_norm > 1e-9 * force.norm() * velocity.norm())) return;
  const Vec3 m = across / across_norm;
  const Vec3 in_plane = estimate.normal - estimate.normal.dot(m) * m;
  const double length = in_plane.norm();
  if (length > 0.3) estimate.normal = in_plane / length;
}

// With f = -lambda (n + mu t): -f leans from n towards the sliding velocity by atan(mu),
// in the plane of the force and the velocity. False when the velocity is along the force.
bool StartFromRatio(const Vec3& force, const Vec3& velocity, double ratio,
                    ContactEstimate& estimate) {
  const double f = force.norm();
  if (!(f > 0.0)) return false;
  const Vec3 a = -force / f;
  const Vec3 across = velocity - velocity.dot(a) * a;
  const double length = across.norm();
  if (!(length > 1e-6 * velocity.norm()) || !(length > 0.0)) return false;
  const double angle = std::atan(ratio);
  estimate.normal = (std::cos(angle) * a - std::sin(angle) * (across / length)).normalized();
  return true;
}

}  // namespace

ContactEstimate SolveFusion(const SolverConfig& config, const Wrench& wrench,
                            const FusionOptions& options) {
  ContactEstimate estimate = IntersectLineOfAction(config, wrench);
  switch (estimate.status) {
    case Status::kOk:
    case Status::kOutsideFrictionCone:  // may be noise on the closed form: the fit decides
      break;
    case Status::kOffTip:
      // At low force, force-direction noise times the lever arm can move the line off
      // the tip (0.5 N, one Mini45 sample: ~4 % of tip contacts). Start from the force
      // direction and let the residual decide: a real shaft contact fails the gate.
      estimate.normal = -wrench.force.normalized();
      break;
    default:  // bad input is final
      return estimate;
  }
  switch (options.friction) {
    case FrictionModel::kFrictionless:
      static_cast<void>(Refine(config, wrench, FrictionlessModel{}, estimate));
      break;
    case FrictionModel::kSlidingDirection:
      StartInSlidingPlane(wrench.force, options.tip_velocity, estimate);
      // No sliding component along the surface: the friction direction is unknown.
      if (!Refine(config, wrench, SlidingModel{options.tip_velocity}, estimate)) {
        static_cast<void>(Refine(config, wrench, FreeForceModel{}, estimate));
      }
      break;
    case FrictionModel::kSlidingKnownRatio: {
      const KnownRatioModel model{SlidingModel{options.tip_velocity}, options.friction_ratio};
      const ContactEstimate closed_form = estimate;
      if (!StartFromRatio(wrench.force, options.tip_velocity, options.friction_ratio, estimate) ||
          !Refine(config, wrench, model, estimate)) {
        estimate = closed_form;
        static_cast<void>(Refine(config, wrench, FreeForceModel{}, estimate));
      }
      break;
    }
    case FrictionModel::kUnknown:
      static_cast<void>(Refine(config, wrench, FreeForceModel{}, estimate));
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
