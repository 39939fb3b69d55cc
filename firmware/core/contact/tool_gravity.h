// The tool's weight and the sensor's offsets: 10 parameters, linear in the wrench.
// For the gravity vector g expressed in the sensor frame (m/s^2, from the arm's
// orientation), a contact-free sensor reads
//   F = m g + F0,   T = (m c) x g + T0
// with m the mass below the sensor, c its centre of mass in the sensor frame, and
// F0, T0 the sensor's offsets (bias).
#pragma once

#include "common/math.h"

namespace tactus::contact {

struct ToolGravity {
  double mass = 0.0;                  // kg
  Vec3 mass_moment = Vec3::Zero();    // m * c, kg*m
  Vec3 force_offset = Vec3::Zero();   // F0, N
  Vec3 torque_offset = Vec3::Zero();  // T0, N*m

  Vec3 CentreOfMass() const { return mass > 0.0 ? Vec3(mass_moment / mass) : Vec3::Zero(); }

  // What the weight alone adds to the reading (offsets excluded).
  Wrench Weight(const Vec3& gravity_in_sensor) const {
    return {mass * gravity_in_sensor, mass_moment.cross(gravity_in_sensor)};
  }
  Wrench Offsets() const { return {force_offset, torque_offset}; }
};

}  // namespace tactus::contact
