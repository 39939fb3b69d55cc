// After a trapped stop (the explorer's every way out ran into something: issue 22), a tool
// left pressed eases off along the force it feels: slowly, a few millimetres at most, and
// never into more force; then it holds. The stop stays latched, as every trip does; this is
// the one motion after it, as a force trip's retract is (controller.h). A stop holding a
// faint force is left as it is. In the generated property runs, 5 s after the stop
// (`explore_property --objects generated --seed N --runs 1 --verbose --after-trip 5`),
// trapped tools held up to 6.0 N before; docs/reliability.md has the figures.
//
// Along the force, the contacts that push on the tool fall first; where two push from
// opposite sides (a tip wedged under a handle), the sum moves as one falls and the other
// rises, and the release holds as soon as the sum grows. Allocation-free.
#pragma once

#include "common/math.h"

namespace tactus::safety {

class TrappedRelease {
 public:
  static constexpr double kStartForceN = 1.0;  // a stop holding less is left as it is
  static constexpr double kDoneForceN = 0.3;   // eased off: it holds from here
  static constexpr double kRiseN = 0.2;        // the force this far above its start: it holds
  static constexpr double kSpeed = 0.002;      // m/s, along the force
  static constexpr double kMaxTravel = 0.003;  // m, from where the stop held

  // One arm cycle of the trapped hold: the tip centre, the force on it (world, pushing the
  // tip away from what it touches) and whether the commanded motion has stopped. The release
  // begins once the brake has stopped the tool with the force still above kStartForceN (the
  // brake itself can press on: a back-off cut short by the stop) and runs once; the velocity
  // to command while it does, zero otherwise.
  Vec3 Update(const Vec3& tip, const Vec3& force, bool at_rest) {
    const double f = force.norm();
    if (!begun_) {
      if (!at_rest || f < kStartForceN) return Vec3::Zero();
      begun_ = active_ = true;
      start_ = tip;
      start_force_ = f;
    }
    if (!active_) return Vec3::Zero();
    if (f < kDoneForceN || f > start_force_ + kRiseN || (tip - start_).norm() >= kMaxTravel) {
      active_ = false;
      return Vec3::Zero();
    }
    return (kSpeed / f) * force;
  }
  // Easing off now (the controller commands Update's velocity; otherwise it brakes and holds).
  bool active() const { return active_; }
  // A new run or a reset: the next trapped stop may release again.
  void Clear() { begun_ = active_ = false; }

 private:
  Vec3 start_ = Vec3::Zero();
  double start_force_ = 0.0;
  bool begun_ = false;
  bool active_ = false;
};

}  // namespace tactus::safety
