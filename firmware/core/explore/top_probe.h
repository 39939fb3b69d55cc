// The top probe's plan (issue 23's skills): once the sides are done, downward touches over the
// last closed contour, its centre and a ring at half its radius, each from just above the
// highest plane that touched or rode onto the object, none lower than the table. A contour too
// small for a ring gets the centre alone.
//
// The explorer owns the touches (the transit over each point, the re-zero, the guarded move
// down, the press and the dwell); this class keeps the points and hands them out in turn.
// Allocation-free.
#pragma once

#include "common/math.h"
#include "common/status.h"
#include "firmware/core/explore/plane_planner.h"

namespace tactus::explore {

struct TopProbeConfig {
  int points = 5;             // the centre plus a ring of points - 1
  double tip_radius = 0.010;  // m
  double floor_z = 0.011;     // m, world: the lowest the tip centre may go
  Status Validate() const;
};

class TopProbe {
 public:
  // Contours of a smaller radius get the centre alone.
  static constexpr double kLeastRingRadius = 0.004;  // m
  // The ring's radius, as a share of the contour's.
  static constexpr double kRingShare = 0.5;
  // The touches start this far above the highest plane's tip underside.
  static constexpr double kClearance = 0.005;  // m
  static constexpr int kMaxPoints = 16;

  Status Configure(const TopProbeConfig& config);
  // Plans the touches over `top`, the last closed plane; `empty_z` is the lowest plane found
  // empty above it (0 for none) and `tip_z` where the tip is now (the touches start no lower).
  void Begin(const PlaneSummary& top, double empty_z, double tip_z);
  // The next touch's point (world x, y; the touch starts at z()): false once every touch is
  // handed out.
  bool Next(Eigen::Vector2d& xy);

  double z() const { return z_; }  // m, where each touch starts
  // The longest a touch goes down: to the top plane's tip underside, or to the floor (in a
  // ring's hole the touch would go down to the table).
  double travel() const { return z_ - floor_z_; }

 private:
  TopProbeConfig config_;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double ring_ = 0.0;
  double z_ = 0.0;
  double floor_z_ = 0.0;
  int index_ = 0;
};

}  // namespace tactus::explore
