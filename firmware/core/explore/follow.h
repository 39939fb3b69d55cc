// The follow (issue 23's skills): the tip slides along the surface's intersection with the
// plane, its normal force regulated to the setpoint (explore/force_loop.h), its tangent speed
// slowed on tight curves and while the force is far from the setpoint, a contact recorded
// every record_spacing of travel once the force has settled in its band. It ends when the
// normal has turned a full circle with the tip back near the plane's first follow point (the
// plane closes), when the contact is lost, when the force stays faint (the bias drifted), when
// the force reading jumps faster than the contact can change it (a sensor step), or on a face
// that looks up.
//
// A plane's follow is one skill across its presses: BeginPlane starts the circle, Resume picks
// it up after each press. The explorer owns the state machine (a re-acquire, a back-off and
// re-zero, the plane closed or marked empty) and the checks every contact state shares (a
// contact off the tip, an undercut); this class keeps the turn, the curvature, the force loop
// and the record spacing. Allocation-free.
#pragma once

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/force_loop.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

struct FollowConfig {
  ForceLoopGains gains;
  double tangent_speed = 0.035;         // m/s on gentle curves
  double curvature_radius_ref = 0.025;  // m: tighter tip paths slow down in proportion
  double record_spacing = 0.002;        // m of tip travel between recorded contacts
  double record_force_band = 0.3;       // of the setpoint: recorded only within it
  int record_settle_cycles = 0;         // arm cycles in the band before recording
  double close_distance = 0.004;        // m from the plane's first follow point
  // A normal pointing up more than this is an undercut: nothing recorded there.
  double undercut_normal_z = 0.10;
  double top_face_normal_z = 0.85;  // |z| of a face that looks up
  // Faint: under weak_contact_n for weak_contact_s.
  double weak_contact_n = 0.3;
  double weak_contact_s = 2.0;
  // A reading jump (ExplorerConfig's jump_*): jump_floor_n 0 turns it off.
  double jump_floor_n = 0.5;
  double jump_stiffness_margin = 2.0;
  double jump_settle_s = 0.1;
  Status Validate() const;
};

class Follow {
 public:
  // Contact lost this many cycles in a row ends the follow.
  static constexpr int kLostCycles = 2;
  // On a face that looks up this many cycles in a row (with a firm force) ends it.
  static constexpr int kTopFaceCycles = 10;
  // The curvature is measured over at least this much travel, so that the normal's noise
  // averages out.
  static constexpr double kBendTravel = 0.005;  // m
  // Round: the normal turned a full circle less this with the tip home, or this much more
  // wherever the tip is.
  static constexpr double kCloseTurnShort = 0.1;  // rad
  static constexpr double kCloseTurnOver = 0.6;   // rad

  enum class Progress : std::uint8_t {
    kFollowing,      // on at velocity; record() says whether this cycle's contact is a point
    kLost,           // contact lost for kLostCycles
    kReadingJumped,  // the force reading stepped faster than the contact can
    kFaint,          // the force faint for weak_contact_s: the detector follows a drift
    kTopFace,        // slid onto a face that looks up: the plane runs over the top here
    kRound,          // the normal went round: the plane closes
  };

  Status Configure(const FollowConfig& config);
  // A run begins: its statistics cleared.
  void ResetRun() { largest_step_fraction_ = 0.0; }

  // A plane's first follow begins at `tip`: the turn, the curvature and the force loop start.
  // `sense`: +1 anticlockwise seen from above (the upright tool's), -1 clockwise (a leaned
  // plane's, explore/lean.h). `undercut_normal_z`: the tip normal's z above which nothing is
  // recorded (the configuration's for an upright tool; higher for a leaned one). `speed_cap`:
  // m/s, the tangent speed's bound (0: none).
  void BeginPlane(const Vec3& tip, int sense = 1);
  void SetPlaneLimits(double undercut_normal_z, double speed_cap) {
    undercut_normal_z_ = undercut_normal_z;
    speed_cap_ = speed_cap;
  }
  // A follow begins (the plane's first, or on after a re-acquire) at `tip`, the press's last
  // tip normal `tip_normal`, and `top_face_cycles` (the press's count on a face that looks up,
  // which counts on).
  void Resume(const Vec3& tip, const Vec3& tip_normal, int top_face_cycles);
  // One cycle: `stiffness` the pooled contact stiffness (N/m), `plane_z` the plane's height.
  Progress Update(const ExplorerInputs& in, double stiffness, double plane_z);

  const Vec3& velocity() const { return velocity_; }  // m/s, world
  bool record() const { return record_; }
  // The last firm contact's outward normal, horizontal (a back-off's way out).
  const Vec3& last_normal() const { return last_normal_; }
  double elapsed_s() const { return follow_s_; }  // since Resume, in contact
  // Cycles of this plane (since BeginPlane) whose contact an upright tool could not follow:
  // its tip normal's z above the configuration's undercut_normal_z.
  int leaning_cycles() const { return leaning_cycles_; }
  // The largest one-sample step of the reading as a fraction of its threshold, this run.
  double largest_step_fraction() const { return largest_step_fraction_; }

 private:
  bool ReadingJumped(const ExplorerInputs& in, double stiffness);

  FollowConfig config_;
  ForceLoop force_loop_;
  Vec3 velocity_ = Vec3::Zero();
  bool record_ = false;
  // The plane's circle.
  int sense_ = 1;
  double undercut_normal_z_ = 0.10;
  double speed_cap_ = 0.0;
  int leaning_cycles_ = 0;
  Vec3 first_follow_ = Vec3::Zero();
  double turned_ = 0.0;
  double travel_since_record_ = 0.0;
  double curvature_ = 0.0;  // rad/m
  double bend_turn_ = 0.0;
  double bend_travel_ = 0.0;
  Vec3 last_normal_ = Vec3::UnitX();  // object outward, horizontal
  Vec3 last_tip_ = Vec3::Zero();
  // This follow.
  int lost_cycles_ = 0;
  int settled_cycles_ = 0;
  int top_face_cycles_ = 0;
  double weak_s_ = 0.0;    // s the force has been under weak_contact_n
  double follow_s_ = 0.0;  // s since Resume
  double largest_step_fraction_ = 0.0;
};

}  // namespace tactus::explore
