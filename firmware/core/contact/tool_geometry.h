// The probe: a fingertip sphere on a shaft, mounted on the wrist F/T sensor.
//
// Sensor frame S (the F/T sensor's measurement frame): origin at the sensor's
// measurement point, +z along the tool, from the sensor towards the tip. The shaft is a
// capsule of radius shaft_radius from the origin to the tip centre; the sphere of
// radius tip_radius around tip_centre is the fingertip. The paper's T_H1 (sphere to
// flange) is flange_from_sensor composed with the translation to tip_centre.
#pragma once

#include "common/math.h"
#include "common/status.h"

namespace tactus::contact {

struct ToolGeometry {
  Vec3 tip_centre{0.0, 0.0, 0.100};  // m, in S
  double tip_radius = 0.010;         // m
  double shaft_radius = 0.004;       // m
  Iso3 flange_from_sensor = Iso3::Identity();

  // Ok, or kInvalidArgument for a non-positive radius, a shaft as thick as the tip, a
  // tip centre closer to the sensor than its radius, or a non-finite value.
  Status Validate() const;

  // Unit vector from the sensor origin to the tip centre.
  Vec3 Axis() const { return tip_centre.normalized(); }

  // Cosine threshold of the cap the shaft covers: an outward normal n with
  // n . (-Axis()) above it lies under the shaft and cannot be touched.
  double CoveredCapCos() const;

  // True when an outward tip normal can be touched (is not under the shaft).
  bool IsReachable(const Vec3& outward_normal) const {
    return -outward_normal.dot(Axis()) <= CoveredCapCos();
  }

  // The tip centre in the flange frame (the paper's T_H1 translation).
  Vec3 TipCentreInFlange() const { return flange_from_sensor * tip_centre; }
};

}  // namespace tactus::contact
