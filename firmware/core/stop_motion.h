// What the tool does after a latched supervisor trip (controller.h): a force trip retracts
// along the contact force; a trapped stop that holds the tool pressed eases off along it
// (safety/trapped_release.h); any other trip brakes to a stop and holds (category 2). Each
// motion goes through the force guard like any other. Allocation-free.
#pragma once

#include "common/math.h"
#include "firmware/core/explore/skill_port.h"
#include "firmware/core/motion/pose_generator.h"
#include "firmware/core/safety/supervisor.h"
#include "firmware/core/safety/trapped_release.h"

namespace tactus {

class StopMotion {
 public:
  // The commanded motion has stopped below this (m/s, rad/s): a trapped stop's release begins.
  static constexpr double kRest = 1e-9;

  // A new run or a reset: the next trip plans its own motion.
  void Clear() {
    retract_planned_ = false;
    release_.Clear();
  }
  // One arm cycle under `trip`, from the generator's state and the force on the tip (world,
  // pushing it away from what it touches): true with the motion to command in `out`; false:
  // brake and hold.
  bool Update(safety::Trip trip, const motion::PoseState& motion, const Vec3& force,
              double retract_m, explore::ExplorerOutputs& out) {
    out = explore::ExplorerOutputs{};
    out.tilt = motion.tilt.position;  // the tool turns no further
    if (trip == safety::Trip::kForceLimit) {
      if (!retract_planned_) {
        const double f = force.norm();
        retract_target_ =
            motion.tip.position + (f > 0.0 ? Vec3(force / f) : Vec3::UnitZ()) * retract_m;
        retract_planned_ = true;
      }
      // Out along the force, as the guard allows (it may be backing into something else).
      out.mode = explore::MotionMode::kPosition;
      out.target = retract_target_;
      return true;
    }
    if (trip != safety::Trip::kTrapped) return false;
    const bool at_rest = motion.tip.velocity.norm() < kRest && motion.tilt.velocity.norm() < kRest;
    const Vec3 v = release_.Update(motion.tip.position, force, at_rest);
    if (!release_.active()) return false;
    out.mode = explore::MotionMode::kVelocity;
    out.target = v;
    return true;
  }

 private:
  bool retract_planned_ = false;
  Vec3 retract_target_ = Vec3::Zero();
  safety::TrappedRelease release_;
};

}  // namespace tactus
