#include "hal/sim/ft_sensor_sim.h"

namespace tactus::sim {

Status FtSensorSimConfig::Validate() const {
  if (!std::isfinite(rate_hz) || !bias.allFinite() || !drift_10min.allFinite() ||
      !resolution.allFinite() || !range.allFinite()) {
    return Status::kNotFinite;
  }
  if (rate_hz <= 0.0 || rate_hz > 1e5 || !noise.Valid() || drift_10min.minCoeff() < 0.0 ||
      resolution.minCoeff() < 0.0 || range.minCoeff() <= 0.0) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

FtSensorSim::FtSensorSim(const FtSensorSimConfig& config)
    : config_(config),
      random_(config.seed),
      period_ns_(static_cast<std::uint64_t>(1e9 / config.rate_hz)) {
  // A random walk of n steps has sigma sqrt(n) * step: n = 600 s * rate.
  drift_step_sigma_ = config.drift_10min / std::sqrt(600.0 * config.rate_hz);
}

Status FtSensorSim::DoRead(std::uint64_t now_ns, hal::FtSample& out) {
  if (now_ns < next_sample_ns_) return Status::kBusy;
  next_sample_ns_ = (next_sample_ns_ == 0 ? now_ns : next_sample_ns_) + period_ns_;
  Vec6 noise_sigma;
  noise_sigma << config_.noise.force_sigma, config_.noise.torque_sigma;
  const Vec6 truth = true_wrench_.AsVector();
  Vec6 raw;
  for (int i = 0; i < 6; ++i) {
    drift_(i) += random_.Normal(0.0, drift_step_sigma_(i));
    double v = truth(i) + config_.bias(i) + drift_(i) + random_.Normal(0.0, noise_sigma(i));
    if (config_.resolution(i) > 0.0)
      v = std::round(v / config_.resolution(i)) * config_.resolution(i);
    raw(i) = std::fmax(-config_.range(i), std::fmin(config_.range(i), v));
  }
  out.timestamp_ns = now_ns;
  out.raw = Wrench::FromVector(raw);
  out.device_status = 0;
  return Status::kOk;
}

}  // namespace tactus::sim
