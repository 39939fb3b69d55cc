// The plane sweep's ways (issue 23: the mission over the skills): the waypoints a transit runs
// through for each leg the sweep decides on, with the tool's tilt at each. The first approach,
// the way to the next plane (upright, or leaning out: explore/lean.h, whose plan this class
// owns), the way to each top point and the way up at the end. A leaned tool always turns
// upright first, round the plane it leaves, before an upright leg.
//
// PlaneSweep decides which plane comes next and where its way runs upright; the explorer
// decides when (it runs the states); this class writes the waypoints. A leg runs capped (at
// the near-object speed) when it ends near the plane's centre, or leaves it downwards.
// Allocation-free.
#pragma once

#include <array>

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/lean.h"
#include "firmware/core/explore/plane_sweep.h"
#include "firmware/core/explore/top_probe.h"
#include "firmware/core/explore/transit.h"
#include "firmware/core/explore/types.h"

namespace tactus::explore {

struct RouteConfig {
  double safe_z = 0.30;  // m: over the object (the way up at the end, the upright tool's way
                         // from the lean side after a leaned plane)
  LeanConfig lean;       // its safe_z is taken from the route's: one height over the object
  Status Validate() const;
};

// A rise that first goes out, at the height the tool is at, from `centre` to at least `radius`
// (where the object's envelope ends: nothing stands above it), so that a tool under an
// overhang (a mushroom's cap, a vase's flare) does not rise into it again. Radius 0: the
// tool rises where it is.
struct WideRise {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;                                  // m
  Eigen::Vector2d fallback = Eigen::Vector2d::UnitX();  // the way out from on the centre
};

class Route {
 public:
  Status Configure(const RouteConfig& config);
  // Upright (a run begins).
  void Reset() { lean_.Reset(); }

  // Each writes `transit`'s waypoints (cleared first) from the tip's position `tip`; `zone`
  // is where legs run capped.

  // A run's first approach: up to safe_z (unless higher), over to `start`, down to `first_z`.
  void FirstApproach(const Vec3& tip, const Eigen::Vector2d& start, double first_z,
                     const NearZone& zone, Transit& transit);
  // The way to the sweep's current plane (PlaneSweep::NextPlane has chosen it): leaning out
  // when the sweep says so, else upright (PlaneSweep::WayFrom); a leaned tool turns upright
  // round `left`, the centre of the plane it leaves, and goes on over safe_z to its far side.
  void ToPlane(const Vec3& tip, const Eigen::Vector2d& left, PlaneSweep& sweep, const Wrist& wrist,
               const NearZone& zone, Transit& transit);
  // The way onto the sweep's current plane with the tool leaning out (the plane tried again).
  void ToLeanedPlane(const Vec3& tip, const PlaneSweep& sweep, const Wrist& wrist,
                     const NearZone& zone, Transit& transit);
  // Upright round `centre`, out as `wide` says, up to the top probe's height, then over the
  // probe's next point: true. With no point left, up to safe_z instead: false (the run's end).
  bool ToTopPoint(const Vec3& tip, const Eigen::Vector2d& centre, TopProbe& probe,
                  const NearZone& zone, Transit& transit, const WideRise& wide = WideRise{});
  // Upright round `centre`, out as `wide` says, then up to safe_z (the run's end).
  void Up(const Vec3& tip, const Eigen::Vector2d& centre, const NearZone& zone, Transit& transit,
          const WideRise& wide = WideRise{});

  // The transit heads for its current waypoint: the wrist's plan takes the waypoint's tilt and
  // the lean's azimuth it stands for.
  void Adopt(const Transit& transit);

  Lean& lean() { return lean_; }
  const Lean& lean() const { return lean_; }

 private:
  // A waypoint with the tool's tilt there and the lean's azimuth it stands for (upright: 0).
  void Add(const Vec3& tip, const Vec3& p, const NearZone& zone, Transit& transit,
           const Vec3& tilt = Vec3::Zero(), double azimuth = 0.0);
  void Add(const Vec3& tip, const Lean::Ways& ways, int n, const NearZone& zone, Transit& transit);
  // Clears the transit and adds a leaned tool's way upright round `centre`: returns where the
  // way goes on from (`tip` when upright already).
  Vec3 Upright(const Vec3& tip, const Eigen::Vector2d& centre, const NearZone& zone,
               Transit& transit);
  // The way out before a wide rise (none for radius 0 or a tool out there already): returns
  // where the way goes on from.
  Vec3 Out(const Vec3& tip, const Vec3& from, const WideRise& wide, const NearZone& zone,
           Transit& transit);

  RouteConfig config_;
  Lean lean_;
  std::array<double, Transit::kMaxWaypoints> azimuth_{};  // each waypoint's lean azimuth
};

}  // namespace tactus::explore
