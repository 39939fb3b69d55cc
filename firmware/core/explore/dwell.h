// The dwell (issue 23's skills): a touch held still at the force setpoint for a number of arm
// cycles, its contact solutions averaged. A top touch lies near the tool's axis, where a
// point's lateral position rests on the force's noise times the lever to the sensor (about
// 0.35 mm per filtered sample at 1.5 N on the 110 mm tool): the mean of 60 is one point.
//
// The explorer owns what the dwell leads to (the next top point) and the check it shares with
// the press (a contact off the tip); this class counts the cycles, the contact's losses, and
// sums the solutions. Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

class Dwell {
 public:
  // Contact lost this many cycles in a row ends the dwell (as it ends a press).
  static constexpr int kLostCycles = 3;

  enum class Progress : std::uint8_t {
    kHolding,    // held still
    kTouchLost,  // no contact this cycle: press on to the setpoint again
    kLost,       // no contact for kLostCycles
    kDone,       // every cycle held: the mean is ready
  };

  // Holds for `cycles` updates in contact (at least one).
  void Begin(int cycles) {
    cycles_ = cycles > 1 ? cycles : 1;
    held_ = solved_ = lost_ = 0;
    point_ = normal_ = Vec3::Zero();
    force_ = 0.0;
  }
  // One cycle: in contact, it is held and its solution summed when the solver gave one.
  Progress Update(const ExplorerInputs& in) {
    if (!in.in_contact) return ++lost_ < kLostCycles ? Progress::kTouchLost : Progress::kLost;
    lost_ = 0;
    if (in.contact_status == Status::kOk) {
      point_ += in.contact_point;
      normal_ += in.tip_normal;
      force_ += in.normal_force;
      ++solved_;
    }
    return ++held_ >= cycles_ ? Progress::kDone : Progress::kHolding;
  }
  // Whether any cycle was solved; then the mean contact point, tip normal (unit; straight
  // down should the normals cancel) and normal force.
  bool solved() const { return solved_ > 0; }
  Vec3 point() const { return point_ / static_cast<double>(solved_); }
  Vec3 normal() const { return normal_.norm() > 0.0 ? Vec3(normal_.normalized()) : -Vec3::UnitZ(); }
  double force() const { return force_ / static_cast<double>(solved_); }

 private:
  int cycles_ = 1;
  int held_ = 0;
  int solved_ = 0;
  int lost_ = 0;
  Vec3 point_ = Vec3::Zero();
  Vec3 normal_ = Vec3::Zero();
  double force_ = 0.0;
};

}  // namespace tactus::explore
