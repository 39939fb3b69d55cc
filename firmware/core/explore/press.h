// The press (issue 23's skills): from a guarded move's first contact, on along its direction
// at a slow speed until the force reaches the setpoint, fitting the contact's stiffness from
// the force against the tip's travel on the way (explore/stiffness_fit.h). It ends with the
// force reached (and the stiffness it measured), the contact lost, held (the setpoint out of
// reach), on a face that looks up where a side was expected, or pressed further than any
// surface could be.
//
// The explorer owns the state machine (what a press leads to: a follow, a dwell, a re-acquire,
// a back-off, the plane marked empty) and the checks every contact state shares (a contact off
// the tip, an undercut); this class keeps the press's direction, clock, travel filter and
// fit, and says what happened each cycle. StiffnessPool pools the presses of a run.
// Allocation-free.
#pragma once

#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/stiffness_fit.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

struct PressConfig {
  double speed = 0.003;  // m/s along the press
  double force_setpoint_n = 1.5;
  // m: a press that goes this far past its guarded move's travel has found no surface.
  double max_travel = 0.006;
  // s: the conditioner's low-pass ahead of the force; the fit lags the travel by the same.
  double filter_time_constant_s = 0.0;
  // A contact normal with |z| above this is on a face that looks up (or down), not a side.
  double top_face_normal_z = 0.85;
  Status Validate() const;
};

class Press {
 public:
  // Contact lost this many cycles in a row ends the press.
  static constexpr int kLostCycles = 3;
  // A face that looks up this many cycles in a row ends it (the plane is above the sides).
  static constexpr int kTopFaceCycles = 5;
  // Held: the setpoint not reached in this many times the time max_travel takes (the table
  // under a top probe in a ring's hole, the force guard between two walls).
  static constexpr double kHeldTravelTimes = 2.0;
  // The fit takes samples whose normal lies within about 78 degrees of the press (cosine
  // above this), whose force is firm, and not yet past the setpoint (the force guard and the
  // brake bend the last samples).
  static constexpr double kFitLeastAlong = 0.2;
  static constexpr double kFitLeastForceN = 0.25;
  static constexpr double kFitMostSetpointShare = 1.05;
  // A press on a stiff contact reaches the setpoint within a few arm cycles of the touch (4-6
  // samples at 7,600-8,000 N/m, where the fit wants 8): from this many, the slope it has is
  // the press's rise stiffness, too noisy for the force loop and the guard (it read 0.9-1.6
  // times the truth) but far closer than the prior for taking the deformation out.
  static constexpr std::uint32_t kRiseLeastSamples = 3;

  enum class Progress : std::uint8_t {
    kPressing,  // on at Velocity()
    kLost,      // contact lost for kLostCycles
    kHeld,      // the setpoint out of reach
    kTopFace,   // on a face that looks up (only when begun with the face rule)
    kReached,   // the force at the setpoint: measured_stiffness() is this press's
    kOvershot,  // further than any surface the guarded move could have found
  };

  Status Configure(const PressConfig& config);

  // Begins along `direction` (normalised here) from `from`, the generator's position (the
  // fit's travel is measured from it). Pressing further than `limit_travel` along the
  // direction from `limit_from` overshoots. `face_rule`: a face that looks up ends the press
  // (a side press; a top probe presses on such a face).
  void Begin(const Vec3& direction, const Vec3& from, const Vec3& limit_from, double limit_travel,
             bool face_rule);
  Progress Update(const ExplorerInputs& in);

  Vec3 Velocity() const { return config_.speed * direction_; }
  const Vec3& direction() const { return direction_; }
  // After kReached: the stiffness along the contact normal (N/m), or 0 when the fit had too
  // few samples or too little spread to say.
  double measured_stiffness() const { return measured_; }
  // When the press reached the setpoint too soon for the fit (measured_stiffness() 0): the
  // slope of its few samples (N/m), or 0 with fewer than kRiseLeastSamples.
  double rise_stiffness() const { return rise_; }
  std::uint32_t fit_samples() const { return fit_.count(); }
  // Cycles in a row on a face that looks up (a follow that begins here counts on).
  int top_face_cycles() const { return top_face_cycles_; }

 private:
  PressConfig config_;
  StiffnessFit fit_;
  Vec3 direction_ = Vec3::UnitX();
  Vec3 from_ = Vec3::Zero();
  Vec3 limit_from_ = Vec3::Zero();
  double limit_travel_ = 0.0;
  bool face_rule_ = true;
  double s_ = 0.0;  // s in contact since it began
  int lost_cycles_ = 0;
  int top_face_cycles_ = 0;
  double travel_filtered_ = 0.0;
  bool travel_primed_ = false;
  double along_sum_ = 0.0;
  double measured_ = 0.0;
  double rise_ = 0.0;
};

// The presses of a run pooled into one stiffness (a running mean over the last presses,
// against each fit's noise): the follow's force loop, the recorded points' deformation and
// the force guard's stops plan with it.
class StiffnessPool {
 public:
  // The mean runs over at most this many presses, then follows the newer ones.
  static constexpr int kMaxPresses = 15;

  // A run begins with `prior` (N/m) and no press.
  void Reset(double prior) {
    value_ = prior;
    stiffest_ = 0.0;
    presses_ = 0;
  }
  // The reading changed (a sensor step): the next press starts the pool again; until then
  // the old value stands.
  void Restart() { presses_ = 0; }
  void Add(double k) {
    value_ = presses_ == 0 ? k : value_ + (k - value_) / (presses_ + 1.0);
    stiffest_ = k > stiffest_ ? k : stiffest_;
    if (presses_ < kMaxPresses) ++presses_;
  }
  double value() const { return value_; }
  double stiffest() const { return stiffest_; }
  int presses() const { return presses_; }

 private:
  double value_ = 2000.0;
  double stiffest_ = 0.0;
  int presses_ = 0;
};

}  // namespace tactus::explore
