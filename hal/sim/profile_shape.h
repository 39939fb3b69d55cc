// A solid of revolution about the z axis from a radius profile r(z): the region
// {0 <= rho <= r(z), z_0 <= z <= z_n} with r linear between the given points. The closed
// section polygon is axis -> (r_0, z_0) -> ... -> (r_n, z_n) -> axis, so the base and the
// top are flat discs (a zero radius closes the end in a point, as a cone's apex).
// Fixed capacity, no heap: it also builds for the Cortex-M7 rig.
#pragma once

#include <array>
#include <cstddef>

#include "common/status.h"
#include "hal/sim/shape.h"

namespace tactus::sim {

struct ProfilePoint {
  double z = 0.0;  // m
  double r = 0.0;  // m
};

class ProfileShape final : public Shape {
 public:
  static constexpr std::size_t kMaxPoints = 1024;

  // kInvalidArgument (and *bad_index set to the offending point) for fewer than two points,
  // more than kMaxPoints, a non-finite value, a negative radius, z not strictly increasing,
  // or every radius zero; otherwise the shape is replaced.
  Status Set(const ProfilePoint* points, std::size_t count, std::size_t* bad_index = nullptr);

  SurfaceQuery Query(const Vec3& p) const override;
  Bounds Box() const override;
  double Volume() const override;
  double SectionRadius(double z) const override;

  std::size_t size() const { return count_; }
  const ProfilePoint& point(std::size_t i) const { return points_[i]; }

 private:
  // Index k with z_k <= z < z_{k+1}, clamped to [0, count - 2].
  std::size_t Segment(double z) const;

  std::array<ProfilePoint, kMaxPoints> points_{};
  std::size_t count_ = 0;
  double max_radius_ = 0.0;
};

}  // namespace tactus::sim
