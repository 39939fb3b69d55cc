#include "firmware/core/explore/top_probe.h"

#include <cmath>

namespace tactus::explore {

Status TopProbeConfig::Validate() const {
  if (!std::isfinite(tip_radius) || !std::isfinite(floor_z)) return Status::kNotFinite;
  if (points < 1 || points > TopProbe::kMaxPoints || !(tip_radius > 0.0))
    return Status::kInvalidArgument;
  return Status::kOk;
}

Status TopProbe::Configure(const TopProbeConfig& config) {
  const Status s = config.Validate();
  if (s == Status::kOk) config_ = config;
  return s;
}

void TopProbe::Begin(const PlaneSummary& top, double empty_z, double tip_z) {
  centre_ = top.centroid;
  ring_ = top.radius > kLeastRingRadius ? kRingShare * top.radius : 0.0;
  // Over the top: the tip's underside clear of the highest plane that touched or rode onto
  // the object (a plane that slid onto a face looking up did not sweep the centre clear).
  z_ = std::fmax(tip_z, std::fmax(top.z, empty_z) + config_.tip_radius) + kClearance;
  floor_z_ = std::fmax(top.z - config_.tip_radius, config_.floor_z);
  index_ = -1;
}

bool TopProbe::Next(Eigen::Vector2d& xy) {
  ++index_;
  const int n = ring_ > 0.0 ? config_.points : 1;
  if (index_ >= n) return false;
  xy = centre_;
  if (index_ > 0) {
    constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
    const double azimuth = kTwoPi * (index_ - 1) / (n - 1);
    xy += ring_ * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
  }
  return true;
}

}  // namespace tactus::explore
