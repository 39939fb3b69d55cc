#include "firmware/core/contact/tool_geometry.h"

namespace tactus::contact {

Status ToolGeometry::Validate() const {
  if (!tip_centre.allFinite() || !std::isfinite(tip_radius) || !std::isfinite(shaft_radius) ||
      !flange_from_sensor.matrix().allFinite()) {
    return Status::kNotFinite;
  }
  if (tip_radius <= 0.0 || shaft_radius <= 0.0 || shaft_radius >= tip_radius ||
      tip_centre.norm() <= tip_radius) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

double ToolGeometry::CoveredCapCos() const {
  const double ratio = shaft_radius / tip_radius;
  return std::sqrt(1.0 - ratio * ratio);
}

}  // namespace tactus::contact
