// The simulated Omni: a scripted stylus (waypoints, linearly interpolated, at the servo rate)
// or a replayed one (recorded samples in order), and a force-feedback sink that keeps what a
// real Omni would render: the last command clipped to the device's 3.3 N. Like the real
// driver it has no staleness timeout of its own (REFERENCE.md section 5): the last force
// persists until the host sends another; `rendered()` reports it so that tests can check the
// host drops it to zero on a stale stream.
#pragma once

#include <array>
#include <cstddef>

#include "hal/haptic_device.h"

namespace tactus::sim {

struct StylusWaypoint {
  double t_s = 0.0;
  Vec3 position = Vec3::Zero();
  bool grey = false;
  bool white = false;
};

struct RenderedForce {
  std::uint64_t timestamp_ns = 0;  // when it was commanded
  Vec3 force = Vec3::Zero();       // as rendered (clipped)
  bool clipped = false;
};

class OmniSim final : public hal::HapticDevice {
 public:
  static constexpr std::size_t kMaxWaypoints = 256;
  static constexpr double kMaxForceN = 3.3;  // Phantom Omni's peak force

  // A script: waypoints with strictly increasing times. kInvalidArgument otherwise (the
  // script is unchanged). Buttons hold their value from a waypoint until the next.
  Status SetScript(const StylusWaypoint* waypoints, std::size_t count);
  // A replay: samples in order of time (not copied: the caller keeps them alive).
  Status SetReplay(const hal::StylusSample* samples, std::size_t count);
  void set_rate_hz(double hz) { period_ns_ = static_cast<std::uint64_t>(1e9 / hz); }

  const RenderedForce& rendered() const { return rendered_; }
  std::size_t force_commands() const { return force_commands_; }

 private:
  Status DoRead(std::uint64_t now_ns, hal::StylusSample& out) override;
  void DoSetForce(std::uint64_t now_ns, const Vec3& force) override;

  std::array<StylusWaypoint, kMaxWaypoints> script_{};
  std::size_t script_count_ = 0;
  const hal::StylusSample* replay_ = nullptr;
  std::size_t replay_count_ = 0;
  std::size_t replay_index_ = 0;
  std::uint64_t period_ns_ = 1'000'000;
  std::uint64_t next_ns_ = 0;
  bool started_ = false;
  RenderedForce rendered_;
  std::size_t force_commands_ = 0;
};

}  // namespace tactus::sim
