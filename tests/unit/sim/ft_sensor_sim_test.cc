// The simulated F/T sensor against its configured statistics.
#include "hal/sim/ft_sensor_sim.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "hal/linux/monotonic_clock.h"

namespace tactus::sim {
namespace {

constexpr std::uint64_t kPeriodNs = 1'000'000;  // 1 kHz

std::vector<Vec6> Record(FtSensorSim& sensor, int samples, std::vector<Vec6>* drift = nullptr) {
  std::vector<Vec6> out;
  hal::FtSample s;
  for (int k = 0; k < samples; ++k) {
    EXPECT_EQ(sensor.Read(static_cast<std::uint64_t>(k + 1) * kPeriodNs, s), Status::kOk);
    out.push_back(s.raw.AsVector());
    if (drift != nullptr) drift->push_back(sensor.drift());
  }
  return out;
}

TEST(FtSensorSim, SixtySecondsMatchTheConfiguredNoise) {
  FtSensorSimConfig config;
  config.bias << 0.8, -1.2, 3.5, 0.02, 0.011, -0.004;
  ASSERT_EQ(config.Validate(), Status::kOk);
  FtSensorSim sensor(config);
  std::vector<Vec6> drift;
  const std::vector<Vec6> r = Record(sensor, 60'000, &drift);
  Vec6 sigma;
  sigma << config.noise.force_sigma, config.noise.torque_sigma;
  for (int i = 0; i < 6; ++i) {
    // White noise from successive differences (the drift moves far less per sample).
    double sq = 0.0, mean = 0.0, step_sq = 0.0;
    for (std::size_t k = 1; k < r.size(); ++k) {
      sq += std::pow(r[k](i) - r[k - 1](i), 2);
      step_sq += std::pow(drift[k](i) - drift[k - 1](i), 2);
    }
    for (const Vec6& v : r) mean += v(i);
    mean /= static_cast<double>(r.size());
    const double measured = std::sqrt(sq / static_cast<double>(r.size() - 1) / 2.0);
    EXPECT_NEAR(measured, sigma(i), 0.10 * sigma(i)) << "axis " << i;
    // Drift: its increments, scaled to 10 minutes, give the configured figure.
    const double drift_10min =
        std::sqrt(step_sq / static_cast<double>(r.size() - 1) * 600.0 * 1000.0);
    EXPECT_NEAR(drift_10min, config.drift_10min(i), 0.10 * config.drift_10min(i)) << "axis " << i;
    // The bias is there (the mean within a few drift sigmas of it).
    EXPECT_NEAR(mean, config.bias(i),
                5.0 * config.drift_10min(i) / std::sqrt(10.0) + 5.0 * sigma(i));
  }
}

TEST(FtSensorSim, SameSeedSameSamplesAndSaturationClips) {
  FtSensorSimConfig config;
  config.seed = 7;
  FtSensorSim a(config), b(config);
  a.SetTrueWrench(Wrench{Vec3(0.0, 0.0, 400.0), Vec3(0.0, 6.0, 0.0)});
  b.SetTrueWrench(Wrench{Vec3(0.0, 0.0, 400.0), Vec3(0.0, 6.0, 0.0)});
  const std::vector<Vec6> ra = Record(a, 1000), rb = Record(b, 1000);
  for (std::size_t k = 0; k < ra.size(); ++k) {
    ASSERT_EQ(ra[k], rb[k]);
    EXPECT_LE(ra[k](2), config.range(2));
    EXPECT_LE(ra[k](4), config.range(4));
  }
  EXPECT_EQ(ra.back()(2), config.range(2));
}

TEST(FtSensorSim, SamplesAtItsRateAndValidatesItsConfiguration) {
  FtSensorSimConfig config;
  FtSensorSim sensor(config);
  hal::FtSample s;
  EXPECT_EQ(sensor.Read(kPeriodNs, s), Status::kOk);
  EXPECT_EQ(sensor.Read(kPeriodNs + kPeriodNs / 2, s), Status::kBusy);
  EXPECT_EQ(sensor.Read(2 * kPeriodNs, s), Status::kOk);
  config.rate_hz = 0.0;
  EXPECT_EQ(config.Validate(), Status::kInvalidArgument);
  config = FtSensorSimConfig{};
  config.bias(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(config.Validate(), Status::kNotFinite);
}

TEST(Clocks, ManualAndMonotonic) {
  hal::ManualClock manual;
  EXPECT_EQ(manual.NowNs(), 0u);
  manual.Advance(3'500'000);
  EXPECT_EQ(manual.NowNs(), 3'500'000u);
  hal::MonotonicClock monotonic;
  const std::uint64_t a = monotonic.NowNs();
  const std::uint64_t b = monotonic.NowNs();
  EXPECT_GT(a, 0u);
  EXPECT_GE(b, a);
}

}  // namespace
}  // namespace tactus::sim
