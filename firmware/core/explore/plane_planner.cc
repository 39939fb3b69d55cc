#include "firmware/core/explore/plane_planner.h"

#include <cmath>

namespace tactus::explore {

Status PlannerConfig::Validate() const {
  const double values[] = {first_z,           max_z, min_step, max_step, max_radius_change,
                           min_contour_radius};
  for (double v : values) {
    if (!std::isfinite(v)) return Status::kNotFinite;
  }
  if (min_step <= 0.0 || max_step < min_step || max_radius_change <= 0.0 || max_z <= first_z ||
      min_contour_radius < 0.0) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

void PlanePlanner::Reset(const PlannerConfig& config) {
  config_ = config;
  count_ = 0;
  have_empty_ = false;
  have_blocked_ = false;
  faces_below_ = 0;
  tried_count_ = 0;
  tried_next_ = 0;
  Begin(config.first_z);
}

bool PlanePlanner::Tried(double z) const {
  for (std::size_t i = 0; i < tried_count_; ++i)
    if (std::abs(tried_[i] - z) < 0.5 * config_.min_step) return true;
  return false;
}

void PlanePlanner::Begin(double z) {
  current_ = PlaneSummary{};
  current_.z = z;
  current_z_ = z;
  sum_points_.setZero();
}

void PlanePlanner::AddContact(const Vec3& point, const Vec3& tip_centre) {
  if (current_.contacts >= kMaxPlaneContacts) return;
  points_[current_.contacts] = point.head<2>();
  tips_[current_.contacts] = tip_centre.head<2>();
  sum_points_ += point.head<2>();
  ++current_.contacts;
}

Eigen::Vector2d PlanePlanner::CurrentCentroid() const {
  return current_.contacts > 0 ? Eigen::Vector2d(sum_points_ / current_.contacts)
                               : Eigen::Vector2d::Zero();
}

Status PlanePlanner::Close() {
  if (current_.contacts < 3) return Status::kNotEnoughData;
  if (count_ >= kMaxPlanes) return Status::kBusy;
  PlaneSummary s = current_;
  s.centroid = CurrentCentroid();
  double sum = 0.0, tip_max2 = 0.0;  // the largest squared distance: one root, not one a point
  for (std::size_t i = 0; i < s.contacts; ++i) {
    sum += (points_[i] - s.centroid).norm();
    tip_max2 = std::fmax(tip_max2, (tips_[i] - s.centroid).squaredNorm());
  }
  s.tip_radius_max = std::sqrt(tip_max2);
  s.radius = sum / s.contacts;
  // Insert sorted by z.
  std::size_t i = count_;
  while (i > 0 && planes_[i - 1].z > s.z) {
    planes_[i] = planes_[i - 1];
    --i;
  }
  planes_[i] = s;
  ++count_;
  return Status::kOk;
}

NextPlane PlanePlanner::NextZ(double& z) const {
  if (count_ == 0) {
    // Nothing closed yet: the first plane, or the first above those out of reach; a plane
    // there that found no object (a top face) is the top.
    z = have_blocked_ ? blocked_above_ + config_.max_step : config_.first_z;
    if (have_empty_ && empty_above_ >= z - 0.5 * config_.min_step) return NextPlane::kTopFound;
    return z > config_.max_z ? NextPlane::kTopFound : NextPlane::kPlane;
  }
  if (count_ >= kMaxPlanes) return NextPlane::kFull;
  for (std::size_t i = 0; i + 1 < count_; ++i) {
    const PlaneSummary& a = planes_[i];
    const PlaneSummary& b = planes_[i + 1];
    if (std::abs(b.radius - a.radius) > config_.max_radius_change &&
        b.z - a.z >= 2.0 * config_.min_step - 1e-9 && !Tried(0.5 * (a.z + b.z))) {
      z = 0.5 * (a.z + b.z);
      return NextPlane::kPlane;
    }
  }
  const PlaneSummary& top = planes_[count_ - 1];
  if (top.radius < config_.min_contour_radius) return NextPlane::kTopFound;
  if (have_empty_ && empty_above_ > top.z) {
    if (empty_above_ - top.z < 2.0 * config_.min_step - 1e-9) return NextPlane::kTopFound;
    z = 0.5 * (top.z + empty_above_);
    return NextPlane::kPlane;
  }
  double step = config_.max_step;
  if (count_ >= 2) {
    const PlaneSummary& below = planes_[count_ - 2];
    const double slope = std::abs(top.radius - below.radius) / std::fmax(top.z - below.z, 1e-9);
    if (slope > 0.0) step = config_.max_radius_change / slope;
  }
  step = std::fmin(config_.max_step, std::fmax(config_.min_step, step));
  z = (have_blocked_ && blocked_above_ > top.z ? blocked_above_ : top.z) + step;
  // Never a plane already tried and left (out of reach, given up): the next one up.
  for (int k = 0; k < 8 && Tried(z); ++k) z += step;
  if (z > config_.max_z) return NextPlane::kTopFound;
  return NextPlane::kPlane;
}

const PlaneSummary& PlanePlanner::Nearest(double z) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < count_; ++i) {
    if (std::abs(planes_[i].z - z) < std::abs(planes_[best].z - z)) best = i;
  }
  return planes_[best];
}

double PlanePlanner::BracketTipRadius(double z) const {
  if (count_ == 0) return 0.0;
  double below = -1.0;
  double above = -1.0;
  for (std::size_t i = 0; i < count_; ++i) {
    if (planes_[i].z <= z) below = planes_[i].tip_radius_max;
    if (planes_[i].z > z && above < 0.0) above = planes_[i].tip_radius_max;
  }
  const double r = std::fmax(below, above);
  return r >= 0.0 ? r : Nearest(z).tip_radius_max;
}

}  // namespace tactus::explore
