// The simulated wrist F/T sensor: the true wrench (contact plus the tool's weight, from
// the rig) plus what a real ATI Mini45 adds. Per axis:
//   raw = quantise(true + bias + drift(t) + white noise), clipped at the range
// - bias: a fixed offset (the sensor's zero error), from the configuration;
// - drift: a random walk, sized so its standard deviation after 10 minutes matches the
//   configured figure (Mini45: Fz zero moved 0.172 N in 10 min; torque ~1.2 mN*m/min);
// - white noise: per-sample sigma (Mini45 at 2 kHz: 0.020/0.019/0.050 N, 0.53/0.53/0.50 mN*m);
// - quantisation to the count size (default 1 mN and 10 uN*m, well below the noise: ATI's
//   "resolution" of 1/16 N is the smallest change it resolves, not its count size; set the
//   counts per unit of the calibration in use), saturation at the range.
// Samples come at the configured rate; every random number from the seeded generator, so
// the same seed gives the same samples bit for bit. REFERENCE.md section 3.
#pragma once

#include "common/random.h"
#include "firmware/config/robot.h"
#include "firmware/core/contact/wrench_noise.h"
#include "hal/ft_sensor.h"

namespace tactus::sim {

struct FtSensorSimConfig {
  double rate_hz = config::Robot().sensor_rate_hz;  // the default robot's
  contact::WrenchNoise noise = config::Robot().sensor_noise;
  Vec6 bias = Vec6::Zero();
  // Standard deviation of the drift after 600 s, per axis (N, N*m).
  Vec6 drift_10min = config::Robot().sensor_drift_10min;
  Vec6 resolution = (Vec6() << 1e-3, 1e-3, 1e-3, 1e-5, 1e-5, 1e-5).finished();
  Vec6 range = config::Robot().sensor_range;
  std::uint64_t seed = 1;

  Status Validate() const;
};

class FtSensorSim final : public hal::FtSensor {
 public:
  explicit FtSensorSim(const FtSensorSimConfig& config);
  // The wrench the rig applies at the sensor now (contact and tool weight).
  void SetTrueWrench(const Wrench& w) { true_wrench_ = w; }
  const Vec6& drift() const { return drift_; }

 private:
  Status DoRead(std::uint64_t now_ns, hal::FtSample& out) override;

  FtSensorSimConfig config_;
  Random random_;
  Wrench true_wrench_;
  Vec6 drift_ = Vec6::Zero();
  Vec6 drift_step_sigma_;
  std::uint64_t period_ns_;
  std::uint64_t next_sample_ns_ = 0;
};

}  // namespace tactus::sim
