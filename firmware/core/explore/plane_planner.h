// The explorer's memory of the contours it has closed, and the choice of the next plane.
//
// Each plane is summarised by its height (the tip centre's z), the centroid of its contact
// points, their mean distance from it (the contour radius) and the largest distance of the
// tip centre from it (how far out the tip went). The next plane is chosen so that
// consecutive contours differ by at most `max_radius_change` (adaptive z spacing: coarse on
// a straight body, fine at a shoulder):
//  1. the lowest pair of neighbouring closed planes whose radii differ by more than that,
//     and that are at least 2 * min_step apart, gets a plane half way between;
//  2. otherwise, above the highest plane by max_radius_change / slope of the top two planes,
//     within [min_step, max_step];
//  3. once a plane above the highest found no object, the gap between them is halved
//     until it is below 2 * min_step; then the top has been found (NextZ says so);
//  4. a highest contour narrower than min_contour_radius is the top as well: the object
//     ends in a point (a cone's apex) or a stem thinner than the tip can contour, where
//     the tip rolls over one object point and the contact's friction no longer behaves as
//     on a face; the top probe then touches it from above.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/math.h"
#include "common/status.h"

namespace tactus::explore {

struct PlaneSummary {
  double z = 0.0;  // m, tip centre height
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double radius = 0.0;          // m, mean distance of the contact points from the centroid
  double tip_radius_max = 0.0;  // m, largest distance of the tip centre from it
  std::uint16_t contacts = 0;
};

struct PlannerConfig {
  double first_z = 0.012;             // m, tip centre of the first plane (tip 2 mm above the base)
  double max_z = 0.40;                // m, no plane above this
  double min_step = 0.003;            // m
  double max_step = 0.015;            // m
  double max_radius_change = 0.002;   // m between consecutive contours
  double min_contour_radius = 0.002;  // m, a narrower highest contour is the top
  Status Validate() const;
};

enum class NextPlane : std::uint8_t { kPlane, kTopFound, kFull };

class PlanePlanner {
 public:
  static constexpr std::size_t kMaxPlanes = 96;

  void Reset(const PlannerConfig& config);

  // The current plane's accumulators.
  void Begin(double z);
  void AddContact(const Vec3& point, const Vec3& tip_centre);
  // Closes the current plane into the summaries (kept sorted by z); kNotEnoughData with
  // fewer than three contacts (the plane is dropped).
  Status Close();
  // The current plane found no object.
  void MarkEmpty() {
    empty_above_ = current_z_;
    have_empty_ = true;
    MarkTried();
  }
  // Presses that met a face looking up before any plane closed and still leave the object's
  // sides to be found higher (a base whose flare reads as one, a foot ring's top).
  static constexpr int kFacesBelowFirst = 2;
  // The current plane's press met a face looking up. Below the first closed plane, the first
  // kFacesBelowFirst of them only move the next plane up (as one out of reach does); any
  // other is MarkEmpty's (this z is above the object's sides).
  void MarkFace() {
    if (count_ == 0 && faces_below_ < kFacesBelowFirst) {
      ++faces_below_;
      MarkUnreachable();
      return;
    }
    MarkEmpty();
  }
  // The current plane was tried and gave nothing to close (empty, or given up): the halving
  // rule does not choose it again (a top face found half way between two planes chose the
  // same plane 3,000 times in the property runs).
  // The current plane's surface is there but out of the tool's reach (its shaft, an
  // undercut): tried, and the next plane above the closed ones starts above it.
  void MarkUnreachable() {
    MarkTried();
    if (!have_blocked_ || current_z_ > blocked_above_) blocked_above_ = current_z_;
    have_blocked_ = true;
  }
  void MarkTried() {
    tried_[tried_next_] = current_z_;
    tried_next_ = (tried_next_ + 1) % kMaxTried;
    if (tried_count_ < kMaxTried) ++tried_count_;
  }

  // The next plane's z.
  NextPlane NextZ(double& z) const;

  std::size_t count() const { return count_; }
  const PlaneSummary& plane(std::size_t i) const { return planes_[i]; }
  // The closed plane nearest in z (count() must be > 0).
  const PlaneSummary& Nearest(double z) const;
  // The largest tip radius of the closed planes bracketing z (or the nearest one).
  double BracketTipRadius(double z) const;
  // The current plane's running centroid and contact count.
  Eigen::Vector2d CurrentCentroid() const;
  std::uint16_t current_contacts() const { return current_.contacts; }
  double current_z() const { return current_z_; }
  // The lowest plane above the closed ones that found no object (0 if none).
  double empty_z() const { return have_empty_ ? empty_above_ : 0.0; }

 private:
  PlannerConfig config_;
  std::array<PlaneSummary, kMaxPlanes> planes_{};
  std::size_t count_ = 0;
  PlaneSummary current_;
  double current_z_ = 0.0;
  Eigen::Vector2d sum_points_ = Eigen::Vector2d::Zero();
  // Contact and tip points of the current plane for the radius (kept in a fixed buffer).
  static constexpr std::size_t kMaxPlaneContacts = 512;  // the bottle's body: ~130
  std::array<Eigen::Vector2d, kMaxPlaneContacts> points_{};
  std::array<Eigen::Vector2d, kMaxPlaneContacts> tips_{};
  double empty_above_ = 0.0;
  bool have_empty_ = false;
  double blocked_above_ = 0.0;
  bool have_blocked_ = false;
  int faces_below_ = 0;
  static constexpr std::size_t kMaxTried = 32;
  std::array<double, kMaxTried> tried_{};
  std::size_t tried_next_ = 0;
  std::size_t tried_count_ = 0;
  bool Tried(double z) const;
};

}  // namespace tactus::explore
