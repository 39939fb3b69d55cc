#include "firmware/core/explore/contact_recorder.h"

#include <cmath>

namespace tactus::explore {

ContactPoint ContactRecorder::Make(const Vec3& contact_point, const Vec3& tip_normal,
                                   double normal_force, double stiffness,
                                   std::uint16_t plane) const {
  const double fn = std::fmax(0.0, normal_force);
  const double deformation = std::fmin(kMaxDeformation, fn / stiffness);
  ContactPoint c;
  c.point = contact_point - deformation * tip_normal;
  c.normal = -tip_normal;
  c.deformation = deformation;
  c.stiffness = stiffness;
  c.normal_force = fn;
  c.plane = plane;
  c.measured_ns = now_ns_;
  c.point_sigma = point_sigma_;
  return c;
}

}  // namespace tactus::explore
