// The tool leaning out from the object (issue 23): a plane the upright tool cannot reach (its
// surface faces down, so the shaft above the tip meets what leans over it) is followed with
// the shaft tilted out, away from the object, by `lean`. This class is the wrist's plan for it.
//
// Why a plan and not only a tilt (docs/motion.md, "The wrist near upright"): a lean carried
// round a full circle turns J4 by a whole turn, and J4 has +-200 degrees; near the table by
// the object the upright tool is within a few degrees of the wrist's singularity (J5 about 0),
// where a lean begun in any direction but the one the wrist already bends in swings J4 faster
// than the arm can. So (tests/bench/wrist_reach, the default arm, the object at 450 mm):
//   - the tool leans (and turns upright again) only at the lean side: the arm's side of the
//     plane's centre, at `arc_radius`, the shaft out (towards the base): J4 stays, J5 grows;
//   - leaned, it goes round at `arc_radius` with the shaft leaning out, in 45-degree octants (no
//     trigonometry: each octant's direction is the last turned by an exact 45 degrees), half
//     a turn to the far side, J4 turning half a turn (to either end of its travel);
//   - the follow starts there and goes round once the other way, J4 from one end of its travel
//     to the other; the next leaned plane starts where this one ended and goes back.
// The upright tool reaches the lean side over safe_z unless it is there already (moving
// sideways upright near the table there crosses the singularity).
//
// Angles are the lean's azimuth round the plane's centre from the lean side, anticlockwise
// seen from above, unwrapped: J4 is about minus it; -pi and pi are both the far side, at the
// two ends of J4's travel. Allocation-free; nothing here runs trigonometry per cycle.
#pragma once

#include <array>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

struct LeanConfig {
  double lean = 0.0;  // rad, the shaft's tilt off vertical on a leaned plane; 0 never leans
  // rad/s: a leaned follow's lean turns with the tip; the follow goes no faster than this
  // turn rate allows (speed <= turn_rate * radius / lean), nor than the force guard's.
  double turn_rate = 0.35;
  Eigen::Vector2d base_xy{0.0, 0.0};  // m, world: the arm's base
  double arc_radius = 0.090;          // m from the plane's centre: where the wrist turns
  double safe_z = 0.30;               // m: the upright tool's way to the lean side
  // The tip normal's z above which an upright tool's contact is an undercut (the explorer's).
  double undercut_normal_z = 0.10;
  // rad: J4's and J6's limits (lower, upper, lower, upper; the controller's arm). The lean stops
  // turning within kJointMargin of one; all zero: not known, no such hold.
  Eigen::Vector4d wrist_limits = Eigen::Vector4d::Zero();
  Status Validate() const;
};

class Lean {
 public:
  static constexpr double kMaxLean = 1.0471975511965976;  // rad, 60 degrees: the tool's bound
  // m/s: a leaned follow's speed cap is never below this (a lean that may hardly turn).
  static constexpr double kLeastSpeedCap = 1e-3;
  // A leaned follow starts this short of the far side (rad of azimuth): on the default arm J4
  // is about minus the azimuth (+-200 degrees) and J6 about it plus J6 at the lean side
  // (+-180 there, of +-360), so one end of the circle is J6's limit; starting there the
  // follow begins at a joint limit.
  static constexpr double kFarBack = 0.25;
  // The lean's azimuth never goes past pi by more than this, and stops turning (the follow
  // goes on, the lean held) within kJointMargin of J4's or J6's limit, until the tip turns
  // back.
  static constexpr double kOverTurn = 0.3;     // rad
  static constexpr double kJointMargin = 0.2;  // rad, 11.5 degrees
  static constexpr int kOctants = 8;
  // The most waypoints a plan adds (an arc over half the circle upright, the lean, the other
  // half leaned, and the legs out, down and in).
  static constexpr int kMaxWays = 12;
  using Ways = std::array<Waypoint, kMaxWays>;

  Status Configure(const LeanConfig& config);
  bool enabled() const { return config_.lean > 0.0; }
  double lean() const { return config_.lean; }
  // Upright (a run begins).
  void Reset();

  bool leaned() const { return leaned_; }
  // The tilt now commanded (a rotation vector, world): zero upright.
  const Vec3& tilt() const { return tilt_; }
  // The lean's unwrapped azimuth (within pi + kOverTurn, see above).
  double azimuth() const { return phi_; }
  // The follow's sense on the leaned plane begun last: +1 anticlockwise (from azimuth -pi), -1
  // clockwise (from pi).
  int sense() const { return sense_; }

  // The way onto a leaned plane at height `z`, centred on `centre`, from `tip` with the wrist
  // at `wrist`: out to the arc, (upright) to the lean side, the lean, round to the far side
  // (towards the end J6 is furthest from: anticlockwise with J6 below zero), in to `r_in` from
  // the centre; a tool leaned at the far side already (the last leaned plane's end) starts
  // there. The follow's sense is set: back round the other way. Returns the number of
  // waypoints written.
  int ToLeanedPlane(const Vec3& tip, const Eigen::Vector2d& centre, double z, double r_in,
                    const Wrist& wrist, Ways& ways);
  // The way from a leaned tool to upright at `tip`'s height: out to the arc, round it to the
  // lean side, upright there. Returns the waypoints written (none when upright). An upright
  // follow begun there moves sideways next to the singularity: a plane after it is
  // approached from the far side (FarSide).
  int ToUpright(const Vec3& tip, const Eigen::Vector2d& centre, Ways& ways);
  // The point at `arc_radius` on the far side of `centre`, at height z.
  Vec3 FarSide(const Eigen::Vector2d& centre, double z);

  // A leaned follow's cycle: the lean turns with the tip round `centre`, held past the
  // circle's ends and near the wrist's limits. The follow's speed cap for `tip` (m/s; 0
  // upright: no cap): the lean turns no faster than turn_rate nor than `guard_rate`, the
  // force guard's for the tool pressed (ExplorerInputs::turn_rate; 0: none).
  void Track(const Vec3& tip, const Eigen::Vector2d& centre, const Wrist& wrist);
  bool holding() const { return holding_; }
  double SpeedCap(const Vec3& tip, const Eigen::Vector2d& centre, double guard_rate) const;

  // The threshold on the tip normal's z above which a contact is an undercut (the surface
  // leans over the shaft) for the tool as it is: leaned, the upright one's angle plus the lean.
  double undercut_normal_z() const {
    return leaned_ ? leaned_undercut_normal_z_ : config_.undercut_normal_z;
  }
  // A transit heads for a waypoint this class planned (or an upright one: tilt zero): the
  // wrist's state is the waypoint's.
  void Adopt(const Vec3& tilt, double azimuth);
  // The tool stays turned as it is now (a transit cut short, a stop): its tilt, the azimuth
  // kept.
  void Hold(const Vec3& tilt) {
    leaned_ = tilt.squaredNorm() > 0.0;
    tilt_ = tilt;
  }

 private:
  // The unit direction of octant k (any k; 0 the lean side, 4 and -4 the far side).
  Eigen::Vector2d Octant(int k) const {
    return octants_[static_cast<std::size_t>(((k % kOctants) + kOctants) % kOctants)];
  }
  // The octant (0 .. 7) nearest the direction `d`.
  int NearestOctant(const Eigen::Vector2d& d) const;
  Vec3 TiltAt(const Eigen::Vector2d& out) const;
  void Put(Ways& ways, int& n, const Vec3& p, const Vec3& tilt, double azimuth) const;

  LeanConfig config_;
  double leaned_undercut_normal_z_ = 0.10;
  double cos_back_ = 1.0;  // of kFarBack
  double sin_back_ = 0.0;
  std::array<Eigen::Vector2d, kOctants> octants_{};  // from the centre, for the centre set
  Eigen::Vector2d far_high_{1.0, 0.0};               // the directions at pi - kFarBack
  Eigen::Vector2d far_low_{1.0, 0.0};                // and at kFarBack - pi
  Eigen::Vector2d octant_centre_{1e9, 1e9};
  void SetOctants(const Eigen::Vector2d& centre);
  bool leaned_ = false;
  Vec3 tilt_ = Vec3::Zero();
  double phi_ = 0.0;        // the lean's azimuth
  double phi_track_ = 0.0;  // the tip's, on a leaned follow (the lean's held past the ends)
  Eigen::Vector2d last_dir_{1.0, 0.0};  // the tip's direction from the centre, last track
  int sense_ = 1;
  // Near a wrist limit: held from hold_phi_ while the tip goes on in hold_sense_.
  bool holding_ = false;
  double hold_phi_ = 0.0;
  double hold_sense_ = 0.0;
  Wrist last_wrist_;
  bool NearLimit(const Wrist& wrist) const;
};

}  // namespace tactus::explore
