// The back-off (issue 23's skills): a short straight move away from a contact, along its force
// when the force is firm enough to say which way away is, never down into the table and never
// on along a motion the force points with. It ends clear, ends still touching (and is begun
// again, a bounded number of times), or finds itself wedged: into something again, held by
// the force guard, or still touching after its repeats. Then the explorer escapes along the
// free path (explore/escape.h).
//
// The explorer owns the state machine (entering kBackOff, what comes after: a re-zero, a plane
// given up, a plane planned again); this class keeps the move, its clock, the force it began
// with and its repeats, and says what happened each cycle. Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"

namespace tactus::explore {

struct BackOffConfig {
  double distance = 0.010;  // m, the move's length
  // m, world: the lowest the tip centre may go (the table's surface plus the tip's radius
  // and a millimetre).
  double floor_z = 0.011;
  // Into something again: the force rises past the larger of twice the setpoint and the force
  // the back-off began with plus the setpoint.
  double force_setpoint_n = 1.5;
  Status Validate() const;
};

class BackOff {
 public:
  // Above this the force's direction is the contact's, not noise: below half a newton a
  // contact being left reads 0.1 N, and backing off along it drove the tip back into a cone
  // at 80 mm/s (12 N).
  static constexpr double kTrustForceN = 0.5;
  // A back-off the guard holds (the tip wedged: a mug's shaft on its rim and the tip on its
  // side, each pushing another way) is wedged after this: a property run sat 830 s in one.
  static constexpr double kTimeoutS = 5.0;
  // A back-off that ends still pressed (it slid along a low-friction face instead of leaving
  // it: a prism's corner read a wrong normal) is begun again along the force it feels this
  // many times, then it is wedged. Re-zeroing there took the contact into the bias: the follow
  // then read 1.4 N in free air and slid 250 mm off the object recording points.
  static constexpr int kMaxRepeats = 2;

  enum class Progress : std::uint8_t {
    kMoving,         // heading for Target()
    kWedged,         // into something again, held, or still touching after its repeats
    kStillTouching,  // arrived, still pressed: begin again (Begin with repeat = true)
    kClear,          // arrived, the tip free
  };

  Status Configure(const BackOffConfig& config);

  // Begins from `commanded` (the generator's position, so the move is continuous). `away` is
  // the force to back off along (pushing the tip away from what it touches; below
  // kTrustForceN, or zero where the force's direction is not to be trusted, `fallback` is
  // taken, or up when that is zero); `pushing` the motion that was pressing, if any: a force
  // that points on along it is a wrong reading (a bias jump read a top press as a pull), and
  // the way back is the way the tip came. `force_n` is the force on the tip now, whatever
  // its direction: what the back-off runs into is measured from it. `repeat`: begun again
  // from a back-off that ended still touching (its repeats count on).
  void Begin(const Vec3& commanded, const Vec3& away, const Vec3& pushing, const Vec3& fallback,
             double force_n, bool repeat);
  // One cycle: `commanded` the generator's position and `at_rest` whether it has stopped; the
  // contact detector's `in_contact` and the force on the tip.
  Progress Update(const Vec3& commanded, bool at_rest, bool in_contact, double force_n, double dt);

  const Vec3& Target() const { return target_; }
  double force_at_begin() const { return force_; }  // N

 private:
  BackOffConfig config_;
  Vec3 target_ = Vec3::Zero();
  double force_ = 0.0;  // N, |force| as the back-off began
  double s_ = 0.0;      // s since it began
  int repeats_ = 0;     // begun again from one that ended still touching
};

}  // namespace tactus::explore
