// The force guard: every motion the controller commands stays slow enough to stop before a
// contact pushes back harder than `stop_force_n`, whatever the object (issue 22).
//
// A contact of stiffness k that begins now, while the tip moves at speed v, goes on for the
// latency L (the force reaches the sensor, the next arm cycle, the arm's own delay and servo
// lag) and then for the jerk-limited brake's distance; its force rises by k times that
// travel. So the guard keeps, every arm cycle,
//
//     k (L v + v^2 / (2 A) + v A / (2 J)) <= budget,
//
// A and J the brake's deceleration and jerk, budget the force the contact may still add:
// for motion that does not leave the present contact, the force a new contact may add to
// it without the sum passing stop_force_n (stop_force_n - |F| straight in, more along the
// surface: force_guard.cc derives it); for the whole motion, stop_force_n - |F| but at least
// half of stop_force_n: what a motion backing out along the force may meet is a new contact,
// and the present one need not fall as it goes (a shaft dragging on an edge). k is the
// presses' pooled stiffness (the explorer's running mean, started again after a reading
// jump) times a margin, or the configuration's max_stiffness until a press has measured one;
// twice that (kTipAndShaft) for a move into untouched space once the run has met the shaft.
// (Planning with the pool's stiffest press instead cost 1.8 % more robot time for no lower
// peak on the 400 generated and 200 built-in property runs.)
// The table is a known surface: the tip's centre never goes below `floor_z`, and it slows
// down towards it so that a stop ends there.
//
// Below the design force the guard only shapes motion; the supervisor's hard limit still
// trips above its own threshold. The stop distance is an upper bound (the jerk-limited brake
// from zero acceleration; docs/reliability.md derives it), so a guarded stop ends short of it.
#pragma once

#include "common/math.h"
#include "common/status.h"

namespace tactus::safety {

struct ForceGuardConfig {
  // Every stop ends with the contact force below this: the nominal peak (issue 22: 4 N).
  double stop_force_n = 4.0;
  // The stiffest contact the configuration allows: assumed until a press measures one.
  double max_stiffness_n_per_m = 10000.0;
  double stiffness_margin = 1.1;  // on the presses' pooled stiffness (its fit's noise)
  // From a force at the sensor to the arm moving on the command made of it: the controller
  // adds the sensor period, the arm cycle (twice: the wait for the next and the step it
  // commands ahead) and the arm's own latency.
  double latency_s = 0.019;
  double deceleration = 0.8;  // m/s^2, the brake's (per axis: the generator's limit)
  double jerk = 100.0;        // m/s^3
  // Below this force its direction is noise: all motion counts as moving into the contact.
  double direction_force_n = 0.3;
  // The tool's turn about the tip centre (ForceGuard::TurnRateCap): its brake (rad/s^2,
  // rad/s^3: the generator's angular limits, per axis of the tilt) and the shaft's length from
  // the tip centre to the sensor (m), the lever a contact on the shaft turns on.
  double turn_deceleration = 8.0;
  double turn_jerk = 1000.0;
  double shaft_length = 0.100;
  // m, world: the lowest the tip centre may go (the table at z = 0, the tip's 10 mm, one more).
  double floor_z = 0.011;
  // Where the object may be: a vertical cylinder on the table (world). A motion that can stop
  // with its tip still outside it meets nothing and is not slowed (0 radius: no envelope,
  // everything is guarded). The rig refuses an object that reaches out of it.
  Eigen::Vector2d envelope_centre = Eigen::Vector2d::Zero();
  double envelope_radius = 0.0;  // m
  double envelope_top = 0.0;     // m, world z
  double tip_radius = 0.010;     // m: the tip sphere's clearance from the envelope counts
  Status Validate() const;
};

class ForceGuard {
 public:
  // The stiffness a move plans with, as a multiple of one contact's, where the tip and the
  // shaft may meet the object together: two contacts that begin together press back as one
  // of their summed stiffness would. A cup's approach at the speed for one contact went from
  // 0.3 N to 4.6 N in 30 ms, the tip on its side and the shaft on its rim (generated seed
  // 1060, 5.05 N peak; PlanningStiffness applies it where the tip and the shaft may meet).
  static constexpr double kTipAndShaft = 2.0;

  Status Configure(const ForceGuardConfig& config);
  const ForceGuardConfig& config() const { return config_; }

  // The largest speed from which a stop (after the latency) travels at most `distance`.
  double StopSpeed(double distance) const;
  // The distance a stop from `speed` travels (latency included).
  double StopDistance(double speed) const;
  // The stiffness the guard plans with, from the presses' pooled stiffness (0: none yet);
  // kTipAndShaft times that where `tip_and_shaft` (the mission's TipAndShaftMayMeet).
  double PlanningStiffness(double stiffest_measured, bool tip_and_shaft = false) const;

  // A velocity target limited so that the motion stays stoppable: `force` is the contact
  // force on the tip (world, pushing the tip away from what it touches), `tip` the tip
  // centre (world), `stiffness` from PlanningStiffness.
  Vec3 LimitVelocity(const Vec3& target, const Vec3& force, const Vec3& tip,
                     double stiffness) const;
  // The speed cap for a straight move along `direction` from `tip` (0 when it may not move
  // that way at all). The floor is not in it: a straight move to a target held above the
  // floor (ClampTarget) ends there, at rest, without overshoot.
  double LineSpeedCap(const Vec3& direction, const Vec3& force, const Vec3& tip,
                      double stiffness) const;
  // True when a velocity is stoppable as above, the floor aside (the controller brakes when
  // it is not; the floor is kept by the targets).
  bool Stoppable(const Vec3& velocity, const Vec3& force, const Vec3& tip, double stiffness) const;
  // The position target held above the floor.
  Vec3 ClampTarget(const Vec3& target) const;

  // The largest rate (rad/s) at which the tool may turn about its tip centre: a point of the
  // shaft moves at the rate times its distance from the tip centre, and the sensor's end, a
  // shaft_length away, moves fastest. A contact met there while the tool turns goes on for the
  // latency and the turn's brake, and may add to the present force whatever its direction
  // (the present contact may be the shaft's own: the guard does not know where it is), so the
  // turn stops within stop_force_n - |F| at the stiffness (none left at or above it: the tool
  // does not turn), or within the tool's clearance from the envelope where that is more. Not
  // shared with the tip's budget: a turn and a slide together are guarded each on its own.
  double TurnRateCap(const Vec3& force, double stiffness, double clearance) const;
  // The angle a stop of the tool's turn from `rate` turns it by (latency included).
  double TurnStopAngle(double rate) const;
  // A lower bound on how far the tool (the segment from the tip centre to the sensor, as wide
  // as the tip sphere) is outside the envelope (<= 0: it may be inside, or there is none).
  double ToolClearance(const Vec3& tip, const Vec3& sensor) const;

 private:
  Vec3 LimitForForce(const Vec3& target, const Vec3& force, const Vec3& tip,
                     double stiffness) const;
  double Budget(const Vec3& rest, const Vec3& force) const;
  Vec3 Rest(const Vec3& v, const Vec3& force) const;
  double RestSpeed(const Vec3& rest, const Vec3& force, double stiffness) const;
  double AwaySpeed(const Vec3& force, double stiffness) const;
  double DownSpeed(double z) const;
  // How far the tip sphere at p is outside the envelope (<= 0: inside or none).
  double Clearance(const Vec3& p) const;
  // The speed a motion from p along `direction` may keep whatever it meets: it stops before
  // the envelope.
  double FreeSpeed(const Vec3& p, const Vec3& direction) const;

  ForceGuardConfig config_;
};

}  // namespace tactus::safety
