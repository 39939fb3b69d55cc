// Maximum-likelihood contact from force and torque together, with the point held on
// the fingertip sphere. Minimises the noise-weighted residual
//   |W^1/2 ((F, T) - (f, p x f))|^2,  p = c + R n,
// by Levenberg-Marquardt from the full-wrench estimate, with a fixed iteration cap.
// It reaches the Cramer-Rao bound of its model where the closed forms do not: the
// full-wrench line is dominated by torque noise times the lever arm, while this fit
// spends the sphere constraint on it.
//
// What it may be told about friction:
//   kUnknown            the force is free (friction of any size and direction)
//   kSlidingDirection   the tip slides with the given velocity relative to the object,
//                       so friction opposes it (the common case during tangent following)
//   kFrictionless       the force is normal
//   kSlidingKnownRatio  as kSlidingDirection, with friction = ratio x normal force (a
//                       ratio learned on the object): robust to torque drift, since the
//                       force alone then fixes the normal
#pragma once

#include "firmware/core/contact/contact_estimate.h"
#include "firmware/core/contact/solver_config.h"

namespace tactus::contact {

enum class FrictionModel : std::uint8_t {
  kUnknown,
  kSlidingDirection,
  kFrictionless,
  kSlidingKnownRatio
};

struct FusionOptions {
  FrictionModel friction = FrictionModel::kUnknown;
  Vec3 tip_velocity = Vec3::Zero();  // sensor frame; used with kSliding*
  double friction_ratio = 0.0;       // used with kSlidingKnownRatio
};

// Status as the full-wrench solver, plus kInconsistent when the residual fails the
// chi-square gate. A sliding velocity with no component along the tip's surface falls
// back to kUnknown.
ContactEstimate SolveFusion(const SolverConfig& config, const Wrench& wrench,
                            const FusionOptions& options = {});

}  // namespace tactus::contact
