#include "firmware/core/contact/paper_rule.h"

namespace tactus::contact {

ContactEstimate SolvePaperRule(const SolverConfig& config, const Wrench& wrench) {
  ContactEstimate estimate;
  estimate.status = CheckWrench(config, wrench);
  if (!estimate.ok()) return estimate;

  const double magnitude = wrench.force.norm();
  estimate.normal = -wrench.force / magnitude;
  estimate.point = config.tool.tip_centre + config.tool.tip_radius * estimate.normal;
  SetForceSplit(estimate, wrench.force);

  // First order: the normal moves with the force direction, dn = -(I - n n^T) dF / |F|.
  const Mat3 projector = Mat3::Identity() - estimate.normal * estimate.normal.transpose();
  const Mat3 force_covariance = config.noise.force_sigma.cwiseAbs2().asDiagonal();
  const double scale = config.tool.tip_radius / magnitude;
  SetPointCovariance(estimate, scale * scale * projector * force_covariance * projector);

  if (!config.tool.IsReachable(estimate.normal)) estimate.status = Status::kOffTip;
  return estimate;
}

}  // namespace tactus::contact
