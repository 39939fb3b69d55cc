#include "hal/sim/verification_probe.h"

#include <cmath>

namespace tactus::sim {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

Status VerificationProbeConfig::Validate() const {
  const double values[] = {probe_radius, arc_from_deg, arc_to_deg, depth,          clearance,
                           approach_s,   dwell_s,      retreat_s,  slide_deg_per_s};
  for (double v : values) {
    if (!std::isfinite(v)) return Status::kNotFinite;
  }
  if (probe_radius <= 0.0 || touches < 1 || touches > 1000 || depth <= 0.0 || clearance <= 0.0 ||
      approach_s <= 0.0 || dwell_s <= 0.0 || retreat_s <= 0.0 || arc_to_deg < arc_from_deg ||
      std::abs(slide_deg_per_s) > 90.0) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

VerificationProbe::VerificationProbe(const VerificationProbeConfig& config, const Vec3& tip_centre,
                                     const Vec3& tool_axis, const Vec3& across, double tip_radius)
    : config_(config),
      tip_centre_(tip_centre),
      axis_(tool_axis.normalized()),
      across_(across.normalized()),
      tip_radius_(tip_radius),
      sphere_(config.probe_radius, Vec3::Zero()) {}

double VerificationProbe::duration_s() const {
  return config_.touches * (config_.approach_s + config_.dwell_s + config_.retreat_s);
}

Vec3 VerificationProbe::Direction(int touch) const {
  const double span = config_.arc_to_deg - config_.arc_from_deg;
  const double a =
      (config_.arc_from_deg + (config_.touches > 1 ? span * touch / (config_.touches - 1) : 0.0)) *
      kDeg;
  return std::cos(a) * across_ + std::sin(a) * axis_;
}

Vec3 VerificationProbe::DirectionAt(double t_s) const {
  const double period = config_.approach_s + config_.dwell_s + config_.retreat_s;
  int i = static_cast<int>(std::floor(t_s / period));
  if (i < 0) i = 0;
  if (i >= config_.touches) i = config_.touches - 1;
  // Time from the dwell's middle, held at the dwell's ends while approaching and retreating.
  const double half = 0.5 * config_.dwell_s;
  double from_middle = t_s - i * period - config_.approach_s - half;
  if (from_middle < -half) from_middle = -half;
  if (from_middle > half) from_middle = half;
  const double span = config_.arc_to_deg - config_.arc_from_deg;
  const double a =
      (config_.arc_from_deg + (config_.touches > 1 ? span * i / (config_.touches - 1) : 0.0) +
       config_.slide_deg_per_s * from_middle) *
      kDeg;
  return std::cos(a) * across_ + std::sin(a) * axis_;
}

int VerificationProbe::DwellingAt(double t_s) const {
  const double period = config_.approach_s + config_.dwell_s + config_.retreat_s;
  if (t_s < 0.0 || t_s >= duration_s()) return -1;
  const int i = static_cast<int>(t_s / period);
  const double local = t_s - i * period;
  return local >= config_.approach_s && local < config_.approach_s + config_.dwell_s ? i : -1;
}

Iso3 VerificationProbe::PoseAt(double t_s) const {
  const double period = config_.approach_s + config_.dwell_s + config_.retreat_s;
  const double clear = tip_radius_ + config_.probe_radius + config_.clearance;
  const double pressed = tip_radius_ + config_.probe_radius - config_.depth;
  int i = static_cast<int>(std::floor(t_s / period));
  if (i < 0) i = 0;
  if (i >= config_.touches) i = config_.touches - 1;
  const double local = t_s - i * period;
  double reach = clear;
  if (t_s >= duration_s()) {
    reach = clear;
  } else if (local < config_.approach_s) {
    reach = clear + (pressed - clear) * (local / config_.approach_s);
  } else if (local < config_.approach_s + config_.dwell_s) {
    reach = pressed;
  } else {
    reach = pressed + (clear - pressed) *
                          ((local - config_.approach_s - config_.dwell_s) / config_.retreat_s);
  }
  return Iso3(Eigen::Translation3d(tip_centre_ + reach * DirectionAt(t_s)));
}

}  // namespace tactus::sim
