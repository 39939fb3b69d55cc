// The transit (issue 23's skills): position moves through a few waypoints (over the object,
// out from a closed plane, down to the next, over a top point), each reached at rest so that
// every plan starts from rest, after a first brake to rest. It is hit by a contact where none
// is expected (once the tip has been free since it began), by a force that grows while a
// contact is still being left, and, when the tip must arrive free (a re-zero comes next), by
// arriving at its last waypoint still touching.
//
// The explorer owns the state machine (what the waypoints are, which legs run capped near the
// object, what comes after, what a hit leads to); this class keeps the waypoints, the leg it
// is on and its brake, and says what happened each cycle. Allocation-free.
#pragma once

#include <array>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"

namespace tactus::explore {

struct TransitConfig {
  // Still leaving a contact, a hit is a force past twice the setpoint.
  double force_setpoint_n = 1.5;
  Status Validate() const;
};

class Transit {
 public:
  static constexpr int kMaxWaypoints = 16;
  // Transits that meet the object again before one arrives (the way up from under a bottle's
  // wide top blocked, each back-off pushed down and the next transit up into it again: a run
  // that went on 850 s): past this many it escapes along the free path; past twice as many it
  // stops trapped.
  static constexpr int kMaxHits = 6;

  enum class Progress : std::uint8_t {
    kBraking,          // to rest before the first plan: hold
    kMoving,           // heading for Target()
    kHit,              // a contact on the way
    kArrivedTouching,  // at the last waypoint still touching, where the tip must arrive free
    kArrived,          // at the last waypoint, at rest
  };

  Status Configure(const TransitConfig& config);

  // What a hit leads to, from the hits since a transit last arrived.
  enum class AfterHit : std::uint8_t { kBackOff, kEscape, kTrapped };
  AfterHit Hit() {
    ++hits_;
    if (hits_ > 2 * kMaxHits) return AfterHit::kTrapped;
    return hits_ > kMaxHits ? AfterHit::kEscape : AfterHit::kBackOff;
  }
  // A transit arrived (or a run begins): the count starts again.
  void ResetHits() { hits_ = 0; }

  // The waypoints, in order; `capped`: the leg to this one runs at the near-object speed;
  // `tilt`: the tool's there (a rotation vector, explore/lean.h). A waypoint past
  // kMaxWaypoints is ignored.
  void Clear() { count_ = 0; }
  void Add(const Vec3& p, bool capped, const Vec3& tilt = Vec3::Zero());
  int count() const { return count_; }
  const Vec3& Last() const {
    return points_[static_cast<std::size_t>(count_ > 0 ? count_ - 1 : 0)];
  }

  // Begins at the first waypoint; `arrive_free`: arriving still touching is a hit.
  void Begin(bool arrive_free);
  // One cycle: `commanded` the generator's position and `commanded_tilt` its tilt, `at_rest`
  // whether both have stopped; the contact detector's `in_contact` and the force on the tip.
  Progress Update(const Vec3& commanded, const Vec3& commanded_tilt, bool at_rest, bool in_contact,
                  double force_n);

  // The waypoint the transit heads for (the last once arrived), whether its leg is capped,
  // and its index.
  const Vec3& Target() const { return points_[static_cast<std::size_t>(Leg())]; }
  const Vec3& TargetTilt() const { return tilts_[static_cast<std::size_t>(Leg())]; }
  bool capped() const { return capped_[static_cast<std::size_t>(Leg())]; }
  int index() const { return index_; }
  int leg() const { return Leg(); }  // the waypoint headed for (the last once arrived)
  bool last_leg() const { return index_ == count_ - 1; }

 private:
  int Leg() const { return index_ < count_ ? index_ : (count_ > 0 ? count_ - 1 : 0); }

  TransitConfig config_;
  std::array<Vec3, kMaxWaypoints> points_{};
  std::array<bool, kMaxWaypoints> capped_{};
  std::array<Vec3, kMaxWaypoints> tilts_{};
  int count_ = 0;
  int index_ = 0;
  bool arrive_free_ = false;
  bool armed_ = false;      // contact-free seen since the transit began
  bool from_rest_ = false;  // the brake to rest is done
  int hits_ = 0;            // transits that met the object since one last arrived
};

}  // namespace tactus::explore
