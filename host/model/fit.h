// Primitive fits to contact points: a circle (per plane, giving the radius profile r(z)),
// a sphere (the paper's verification, and spherical objects) and a cylinder with its
// axis. Each starts algebraically and then minimises the geometric residuals
// (distance to the surface) by Gauss-Newton / Levenberg-Marquardt.
#pragma once

#include <vector>

#include "common/math.h"

namespace tactus::host::model {

struct CircleFit {
  bool ok = false;
  double cx = 0.0, cy = 0.0, radius = 0.0;
  double rms = 0.0;  // of the geometric residuals
};
struct SphereFit {
  bool ok = false;
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
  double rms = 0.0;
  Vec3 algebraic_centre = Vec3::Zero();  // the linear start, for comparison
  double algebraic_radius = 0.0;
};
struct CylinderFit {
  bool ok = false;
  Vec3 point = Vec3::Zero();  // on the axis, nearest the points' centroid
  Vec3 axis = Vec3::UnitZ();  // unit, pointing up (z >= 0)
  double radius = 0.0;
  double rms = 0.0;
};

// x, y of each point (z ignored). Needs three points not on a line.
CircleFit FitCircle(const std::vector<Vec3>& points);
// Needs four points not on a plane.
SphereFit FitSphere(const std::vector<Vec3>& points);
// Needs six points; the start axis is the normals' least-varying direction when normals are
// given (same length as points), else z.
CylinderFit FitCylinder(const std::vector<Vec3>& points, const std::vector<Vec3>& normals = {});

}  // namespace tactus::host::model
