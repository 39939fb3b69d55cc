// Cramer-Rao bounds of the contact point for the benchmark, computed independently of
// the solvers: central-difference Jacobians of the measurement model, Fisher
// information H^T W H, and the point block of its inverse.
#pragma once

#include <Eigen/Dense>

#include "common/math.h"
#include "firmware/core/contact/tool_geometry.h"
#include "firmware/core/contact/wrench_noise.h"

namespace tactus::bench {

enum class CrbModel {
  kForceOnlyFrictionless,  // what the paper's rule assumes: F only, force along -n
  kFreeForce,              // F and T, friction of any size and direction
  kSliding,                // F and T, friction opposes the known sliding direction
  kFrictionless,           // F and T, force along -n
};

struct TrueContact {
  Vec3 normal;
  Vec3 slide;  // unit tangent, the tip's sliding direction
  double normal_force;
  double friction_force;
};

// Mean-square bound on the 3-D point error (m^2): R^2 trace(C_ab).
double PointCrbSq(CrbModel model, const contact::ToolGeometry& tool,
                  const contact::WrenchNoise& noise, const TrueContact& contact);

}  // namespace tactus::bench
