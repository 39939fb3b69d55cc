// The guarded move (issue 23's skills): a straight move at a set speed along a direction,
// until the contact detector fires or the tip has travelled its distance. A move that heads
// down stops short of the floor: the force guard slows a motion towards the floor in
// proportion to what is left of it, so the floor itself would be reached only after ever more
// time (a ring's hole took the top probe 400 s to the table).
//
// The explorer owns what a contact or the end of the travel leads to (a press, another
// search direction, the plane given up); this class keeps the direction, where the move began
// and how far it may go. Allocation-free.
#pragma once

#include <cmath>
#include <cstdint>

#include "common/math.h"

namespace tactus::explore {

class GuardedMove {
 public:
  // A move down ends this far above the floor.
  static constexpr double kFloorArrival = 0.0005;  // m

  enum class Progress : std::uint8_t {
    kMoving,     // on along the direction
    kContact,    // the contact detector fired
    kMaxTravel,  // the travel is used up without one
  };

  // From `from` along `direction` (any length but zero) for `travel`, at `speed`; a move
  // with a downward part ends kFloorArrival above `floor_z`.
  void Begin(const Vec3& direction, double travel, const Vec3& from, double speed, double floor_z) {
    direction_ = direction.normalized();
    start_ = from;
    speed_ = speed;
    travel_ = travel;
    if (direction_.z() < 0.0)
      travel_ = std::fmin(travel, (from.z() - floor_z - kFloorArrival) / -direction_.z());
  }
  // One cycle, from the measured tip centre and the contact detector.
  Progress Update(const Vec3& tip, bool in_contact) const {
    if (in_contact) return Progress::kContact;
    return (tip - start_).dot(direction_) < travel_ ? Progress::kMoving : Progress::kMaxTravel;
  }
  // The velocity it commands.
  Vec3 Velocity() const { return speed_ * direction_; }
  const Vec3& direction() const { return direction_; }
  const Vec3& start() const { return start_; }
  double travel() const { return travel_; }  // m along the direction, the floor's cut in

 private:
  Vec3 direction_ = Vec3::UnitX();
  Vec3 start_ = Vec3::Zero();
  double speed_ = 0.0;
  double travel_ = 0.0;
};

}  // namespace tactus::explore
