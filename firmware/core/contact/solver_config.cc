#include "firmware/core/contact/solver_config.h"

namespace tactus::contact {

Status SolverConfig::Validate() const {
  const Status tool_status = tool.Validate();
  if (tool_status != Status::kOk) return tool_status;
  if (!noise.Valid() || !(min_force_n > 0.0) || !(friction_cone_mu > 0.0) || !range.allFinite() ||
      range.minCoeff() <= 0.0 || max_iterations < 1 || max_iterations > 50 || !(chi2_gate > 0.0)) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

Status CheckWrench(const SolverConfig& config, const Wrench& wrench) {
  if (!AllFinite(wrench)) return Status::kNotFinite;
  if ((wrench.AsVector().cwiseAbs() - config.range).maxCoeff() >= 0.0) return Status::kSaturated;
  if (wrench.force.norm() < config.min_force_n) return Status::kForceTooSmall;
  return Status::kOk;
}

}  // namespace tactus::contact
