// Teleoperation as a skill of the core: the operator's tip target (a haptic device's stylus,
// scaled and turned into the world by the host) in, a velocity towards it out (the distance
// left over `tracking_time_s`, at most `max_speed`). A velocity, not a position move, so that
// the force guard can pass the part of it that backs out of a contact while it slows the part
// that presses in or slides: a position move is capped as a whole, and a tip held back on a
// curved surface would cut inside it towards a target running ahead. It runs
// inside the Controller, so the operator's motion goes through the same force guard,
// supervisor, watchdogs and latched stop as an autonomous exploration (issue 22): the host
// only turns stylus readings into targets.
//
// The operator also turns the tool: each target carries a tilt (a rotation vector off the
// home orientation, world frame, as ExplorerOutputs::tilt; the Controller bounds it to
// max_tilt_rad), so a stylus turned by hand leans the shaft away from what it would meet
// (an undercut, the inside of a handle). While the tip holds, the tool holds its turn too.
//
// The target is held inside the supervisor's workspace (less a margin), so that reaching past
// its edge stops the tip there instead of tripping. A target that goes stale (no new one for
// `stale_s`: the device's stream stopped) is replaced by the tip holding where it is
// commanded; a fresh one moves it again.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/explorer.h"

namespace tactus::teleop {

struct TeleopConfig {
  double stale_s = 0.05;    // no target for this long: hold
  double max_speed = 0.05;  // m/s, the tip's speed towards the target (the guard may cap lower)
  double tracking_time_s = 0.05;    // the velocity: the distance left over this
  double workspace_margin = 0.002;  // m inside the supervisor's workspace box
  Status Validate() const;
};

class TeleopSkill {
 public:
  // kInvalidArgument for a bad configuration or an empty box.
  Status Configure(const TeleopConfig& config, const Vec3& workspace_lower,
                   const Vec3& workspace_upper);
  // From rest at `tip`, the tool at `tilt`: holds until the first target.
  void Start(const Vec3& tip, std::uint64_t now_ns, const Vec3& tilt = Vec3::Zero());
  // A fresh target (world, tip centre) and the tool's tilt with it; a non-finite one is
  // ignored (and counted).
  void Offer(const Vec3& target, std::uint64_t now_ns, const Vec3& tilt = Vec3::Zero());
  // This arm cycle's motion: to the latest target while it is fresh, else hold (and hold
  // while the sensor re-zeroes: the tip must be still and free).
  // `commanded`, `commanded_tilt`: where the controller's motion is now (world, tip centre)
  // and the tool's commanded tilt (held while the tip holds).
  explore::ExplorerOutputs Update(std::uint64_t now_ns, bool rezeroing, const Vec3& commanded,
                                  const Vec3& commanded_tilt = Vec3::Zero());

  bool stale() const { return stale_; }
  std::uint32_t stale_cycles() const { return stale_cycles_; }
  std::uint32_t rejected() const { return rejected_; }
  std::uint32_t clamped() const { return clamped_; }
  const Vec3& target() const { return target_; }
  const Vec3& tilt() const { return tilt_; }

 private:
  TeleopConfig config_;
  Vec3 lower_ = Vec3::Zero();
  Vec3 upper_ = Vec3::Zero();
  Vec3 target_ = Vec3::Zero();
  Vec3 tilt_ = Vec3::Zero();
  std::uint64_t last_ns_ = 0;
  bool have_target_ = false;
  bool stale_ = true;
  std::uint32_t stale_cycles_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t clamped_ = 0;
};

}  // namespace tactus::teleop
