#include "firmware/core/contact/wrench_solver.h"

#include "firmware/core/contact/tip_contact_model.h"

namespace tactus::contact {

ContactEstimate IntersectLineOfAction(const SolverConfig& config, const Wrench& wrench) {
  ContactEstimate estimate;
  estimate.status = CheckWrench(config, wrench);
  if (!estimate.ok()) return estimate;

  const Vec3& force = wrench.force;
  const double magnitude_sq = force.squaredNorm();
  const Vec3 direction = force / std::sqrt(magnitude_sq);
  const Vec3 closest = force.cross(wrench.torque) / magnitude_sq;  // r0
  const Vec3 offset = closest - config.tool.tip_centre;
  const double along = direction.dot(offset);
  const double radius = config.tool.tip_radius;
  const double discriminant = along * along - (offset.squaredNorm() - radius * radius);
  if (discriminant < 0.0) {
    estimate.status = Status::kOffTip;
    return estimate;
  }
  // The smaller root: the point where the line, followed along F, enters the sphere.
  const double s = -along - std::sqrt(discriminant);
  estimate.point = closest + s * direction;
  estimate.normal = (estimate.point - config.tool.tip_centre) / radius;
  estimate.normal.normalize();
  SetForceSplit(estimate, force);

  if (!config.tool.IsReachable(estimate.normal)) {
    estimate.status = Status::kOffTip;
  } else if (estimate.friction_ratio > config.friction_cone_mu) {
    estimate.status = Status::kOutsideFrictionCone;
  }
  return estimate;
}

ContactEstimate SolveFullWrench(const SolverConfig& config, const Wrench& wrench) {
  ContactEstimate estimate = IntersectLineOfAction(config, wrench);
  if (estimate.status == Status::kOk || estimate.status == Status::kOutsideFrictionCone) {
    SetPointCovariance(estimate, FreeForcePointCovariance(config, estimate.normal, estimate.force));
  }
  return estimate;
}

}  // namespace tactus::contact
