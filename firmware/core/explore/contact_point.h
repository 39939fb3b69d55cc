// A contact the explorer records: a point on the object's surface and its normal.
#pragma once

#include <cstdint>

#include "common/math.h"

namespace tactus::explore {

struct ContactPoint {
  Vec3 point = Vec3::Zero();   // world, corrected to the undeformed surface
  Vec3 normal = Vec3::Zero();  // world, the object's outward normal
  double deformation = 0.0;    // m, removed along the normal
  double stiffness = 0.0;      // N/m used for it
  double normal_force = 0.0;   // N
  std::uint16_t plane = 0;     // index of the plane (0, 1, ...) or 0xFFFF for the top
  // When it was measured (the controller's clock; recorded contacts may go out a few points of
  // travel later, explore/pending_contacts.h), and the solver's point sigma then, m.
  std::uint64_t measured_ns = 0;
  double point_sigma = 0.0;
};

}  // namespace tactus::explore
