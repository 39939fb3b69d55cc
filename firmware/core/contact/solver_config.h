// Configuration shared by the contact solvers.
#pragma once

#include "common/math.h"
#include "firmware/core/contact/tool_geometry.h"
#include "firmware/core/contact/wrench_noise.h"

namespace tactus::contact {

struct SolverConfig {
  ToolGeometry tool;
  WrenchNoise noise;              // of the wrench handed to the solver
  double min_force_n = 0.1;       // below this no contact is solved
  double friction_cone_mu = 0.8;  // a force tilted beyond atan(mu) is flagged
  // Sensor range; an axis at or beyond it reads as saturated.
  Vec6 range = WrenchNoise::Mini45Range();
  // Fusion: Gauss-Newton / Levenberg-Marquardt iterations from the closed form. One step
  // from that consistent start already places the point as well as a converged fit; the
  // second settles the residual for the chi-square gate (docs/contact.md).
  int max_iterations = 2;
  // Fusion: a weighted residual above this (chi-square, at most 3 degrees of freedom)
  // means the wrench is not one contact on the tip.
  double chi2_gate = 40.0;

  Status Validate() const;
};

// The checks every solver makes first: finite, not saturated, strong enough.
Status CheckWrench(const SolverConfig& config, const Wrench& wrench);

}  // namespace tactus::contact
