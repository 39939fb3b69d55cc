// The plane sweep's bookkeeping (issue 23: the mission over the skills): which plane comes
// next and the way there from where the tip is, how long a plane has gone on and how often
// its follow lost the surface, when a plane is given up, and when the sides are done and the
// top comes next. It owns the plane planner (plane_planner.h) and the run's counts; the
// explorer owns the states and carries out what this decides. Allocation-free.
#pragma once

#include <array>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/plane_planner.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

struct SweepConfig {
  PlannerConfig planes;
  Eigen::Vector2d centre_guess{0.45, 0.0};        // m, world: the first planes' centre
  double search_radius = 0.090;                   // m, the first approach's distance from it
  double start_azimuth = 3.14159265358979323846;  // rad, of the first approach point
  double clearance = 0.008;  // m outside the contour when moving between planes
  double max_plane_s = 120.0;
  int max_losses_per_plane = 200;
  int max_transit_replans = 2;
  bool lean = false;  // a plane out of reach upright is tried again leaning out
  Status Validate() const;
};

class PlaneSweep {
 public:
  // Planes given up (searched or followed without closing) before the sides are left for
  // the top.
  static constexpr int kMaxGivenUp = 8;
  // Planes left as out of reach before the sides are given up for the top probe (a bowl's
  // undercut side, from its foot to its rim, 15 mm apart).
  static constexpr int kMaxUnreachablePlanes = 40;
  // A tip this close to the plane's centre (m) goes out along the first approach's azimuth.
  static constexpr double kOnCentre = 0.005;

  using Waypoints = std::array<Vec3, 3>;

  Status Configure(const SweepConfig& config);
  // A run begins: no planes, the counts cleared, the centre guessed.
  void Start();

  // The next plane and the way there from `tip`: out from the plane's centre at the tip's
  // height, down (or up) to the plane, in to the contour's clearance. False when the sides
  // are done (the top comes next). The plane's time and losses start again either way.
  bool Next(const Vec3& tip, Waypoints& way) {
    if (!NextPlane()) return false;
    WayFrom(tip, way);
    return true;
  }
  // The same in two steps: the next plane (false when the sides are done), then the upright
  // way to it from `tip`.
  bool NextPlane();
  void WayFrom(const Vec3& tip, Waypoints& way);
  // The plane is tried again with the tool leaning out (explore/lean.h): its time, losses and
  // follow start again, its contacts are kept.
  void Again();
  // The current plane is followed with the tool leaning out; the next one will be.
  bool leaned() const { return leaned_; }
  void LeanNext() { lean_next_ = true; }
  // The distance from the centre a way to the plane ends at (the contour's clearance).
  double r_in() const { return r_in_; }
  // Robot time on the plane (searching, pressing, following): true once past max_plane_s.
  bool Tick(double dt);
  // A loss of the surface on this plane: true past max_losses_per_plane.
  bool CountLoss() { return ++losses_ > config_.max_losses_per_plane; }
  // The plane is given up: closed if it has three contacts, else empty when `counts` (not
  // when it is out of reach). True when the sides are done.
  bool GiveUp(bool counts);
  // The plane's surface is there but out of the tool's reach.
  void MarkUnreachable();
  // The way to the plane met the object before it arrived: true (planned again) up to
  // max_transit_replans times a plane.
  bool Replan();
  // Arrived on the plane.
  void Arrived() { replans_ = 0; }

  // What a back-off on the sides backed off from.
  enum class BackedOffFrom : std::uint8_t {
    kPlane,       // the plane (a contact off the tip, an undercut, a lost surface)
    kWay,         // the way to a plane, before its last leg: says nothing about the plane
    kSearchHere,  // the way's last leg at the plane's z (the surface is nearer than the
                  // planes below said), or a follow that could not trust its reading
  };
  enum class AfterBackOff : std::uint8_t {
    kSearchHere,   // re-zero and search from here
    kReplan,       // the plane planned again
    kUnreachable,  // the plane left as out of reach (not empty; the run goes on above it)
    kGiveUp,       // the plane given up
    kLeanOut,      // the plane tried again with the tool leaning out (SweepConfig::lean)
  };
  // A back-off on the sides ended clear: what comes next. `out_of_reach`: it backed off from
  // a shaft contact or an undercut. Anything but a search from here means something sticks
  // out where the planes have not been (an overhang, a wider object above): the next way
  // rises wide.
  AfterBackOff BackedOff(BackedOffFrom from, bool out_of_reach);
  // Something sticks out where the planes have not been: the next way rises at the search
  // radius.
  void RiseWide() { wide_rise_ = true; }
  // The plane's follow began (its circle counts on across presses).
  void StartFollow() { follow_started_ = true; }
  bool follow_started() const { return follow_started_; }

  // Where the plane is searched for: the nearest closed plane's centroid (the guess before).
  const Eigen::Vector2d& centre() const { return centre_; }
  // The centre the tip searches towards: the plane's own contacts' once it has three.
  Eigen::Vector2d SearchCentre() const {
    return planner_.current_contacts() >= 3 ? planner_.CurrentCentroid() : centre_;
  }
  // Horizontal, from the search centre out to `tip` (up when on it).
  Vec3 Outward(const Vec3& tip) const;

  PlanePlanner& planner() { return planner_; }
  const PlanePlanner& planner() const { return planner_; }
  const SweepConfig& config() const { return config_; }
  std::uint16_t given_up() const { return given_up_; }
  std::uint16_t unreachable() const { return unreachable_; }

 private:
  SweepConfig config_;
  PlanePlanner planner_;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double plane_s_ = 0.0;
  int losses_ = 0;
  int replans_ = 0;
  bool wide_rise_ = false;
  bool follow_started_ = false;
  bool leaned_ = false;
  bool lean_next_ = false;
  double r_in_ = 0.0;
  std::uint16_t given_up_ = 0;
  std::uint16_t unreachable_ = 0;
};

}  // namespace tactus::explore
