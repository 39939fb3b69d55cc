// The full-wrench solver (Bicchi, Salisbury and Brock, "Contact sensing from force
// measurements", IJRR 1993). A point contact at p gives T = p x F about the sensor
// origin, so the force acts along the line r0 + s * F/|F| with r0 = (F x T) / |F|^2.
// The contact is where that line enters the fingertip sphere: the root with F . n < 0
// (n outward). Works under friction (the line does not need to pass the centre).
//   - no real root: the line misses the tip, the contact is elsewhere (the shaft): kOffTip
//   - root under the shaft, where nothing can touch: kOffTip
//   - tilt beyond the friction cone: kOutsideFrictionCone (the estimate is still filled)
#pragma once

#include "firmware/core/contact/contact_estimate.h"
#include "firmware/core/contact/solver_config.h"

namespace tactus::contact {

ContactEstimate SolveFullWrench(const SolverConfig& config, const Wrench& wrench);

// The same intersection without the covariance (the fusion solver's starting point).
ContactEstimate IntersectLineOfAction(const SolverConfig& config, const Wrench& wrench);

}  // namespace tactus::contact
