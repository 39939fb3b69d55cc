// The seed paper's contact rule (its eq. 2): a frictionless contact on a sphere pushes
// through the centre, so the contact lies where the force enters the sphere:
//   P = c + R * n,  n = -F / |F|.
// The paper writes P = R * (Fx, Fy, -Fz) / |F| about the sphere centre: its sensor
// reports x and y with the opposite sign to ours and z along the tool towards the flange.
// Here F is the force the object applies to the tip, in the sensor frame (+z towards
// the tip), so one sign covers all three axes. Uses the force only; under friction the
// point is biased by about R * atan(mu) along the surface.
#pragma once

#include "firmware/core/contact/contact_estimate.h"
#include "firmware/core/contact/solver_config.h"

namespace tactus::contact {

ContactEstimate SolvePaperRule(const SolverConfig& config, const Wrench& wrench);

}  // namespace tactus::contact
