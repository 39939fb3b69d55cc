#include "firmware/core/explore/plane_sweep.h"

#include <cmath>

namespace tactus::explore {
Status SweepConfig::Validate() const {
  const Status planes_ok = planes.Validate();
  if (planes_ok != Status::kOk) return planes_ok;
  if (!centre_guess.allFinite() || !std::isfinite(search_radius) || !std::isfinite(start_azimuth) ||
      !std::isfinite(clearance) || !std::isfinite(max_plane_s))
    return Status::kNotFinite;
  if (search_radius <= 0.0 || clearance <= 0.0 || max_plane_s <= 0.0 || max_losses_per_plane < 1 ||
      max_transit_replans < 0)
    return Status::kInvalidArgument;
  return Status::kOk;
}

Status PlaneSweep::Configure(const SweepConfig& config) {
  const Status s = config.Validate();
  if (s != Status::kOk) return s;
  config_ = config;
  Start();
  return Status::kOk;
}

void PlaneSweep::Start() {
  planner_.Reset(config_.planes);
  centre_ = config_.centre_guess;
  plane_s_ = 0.0;
  losses_ = 0;
  replans_ = 0;
  wide_rise_ = false;
  follow_started_ = false;
  leaned_ = false;
  lean_next_ = false;
  r_in_ = config_.search_radius;
  given_up_ = 0;
  unreachable_ = 0;
}

bool PlaneSweep::NextPlane() {
  losses_ = 0;
  plane_s_ = 0.0;
  leaned_ = lean_next_ && config_.lean;
  lean_next_ = false;
  double z = 0.0;
  if (planner_.NextZ(z) != NextPlane::kPlane) return false;
  planner_.Begin(z);
  follow_started_ = false;
  const bool have = planner_.count() > 0;
  centre_ = have ? planner_.Nearest(z).centroid : config_.centre_guess;
  r_in_ = have ? planner_.BracketTipRadius(z) + config_.clearance : config_.search_radius;
  return true;
}

void PlaneSweep::Again() {
  losses_ = 0;
  plane_s_ = 0.0;
  follow_started_ = false;
  leaned_ = true;
}

void PlaneSweep::WayFrom(const Vec3& tip, Waypoints& way) {
  const double z = planner_.current_z();
  const double r_out = r_in_;
  const Eigen::Vector2d from = tip.head<2>() - centre_;
  // Out from the centre towards the tip: its direction as a unit vector, not as an azimuth
  // through atan2, cos and sin (about 2,000 instructions of the M7's software libm on the step
  // that closes a plane, the costliest of a run: docs/target.md).
  const Eigen::Vector2d out_dir =
      from.norm() > kOnCentre ? Eigen::Vector2d(from / from.norm()) : Dir(config_.start_azimuth);
  double r_here = std::fmax(r_out, from.norm());
  if (wide_rise_) r_here = std::fmax(r_here, config_.search_radius);
  wide_rise_ = false;
  way[0] = At(centre_ + r_here * out_dir, tip.z());
  way[1] = At(centre_ + r_here * out_dir, z);
  way[2] = At(centre_ + r_out * out_dir, z);
}

bool PlaneSweep::Tick(double dt) {
  plane_s_ += dt;
  return plane_s_ > config_.max_plane_s;
}

bool PlaneSweep::GiveUp(bool counts) {
  if (counts) ++given_up_;
  if (planner_.current_contacts() >= 3) {
    static_cast<void>(planner_.Close());
  } else if (counts) {
    planner_.MarkEmpty();
  }
  planner_.MarkTried();
  return given_up_ > kMaxGivenUp || unreachable_ > kMaxUnreachablePlanes;
}

void PlaneSweep::MarkUnreachable() {
  ++unreachable_;
  planner_.MarkUnreachable();
}

bool PlaneSweep::Replan() {
  if (replans_ >= config_.max_transit_replans) return false;
  ++replans_;
  return true;
}

PlaneSweep::AfterBackOff PlaneSweep::BackedOff(BackedOffFrom from, bool out_of_reach) {
  if (from == BackedOffFrom::kSearchHere) return AfterBackOff::kSearchHere;
  RiseWide();
  // Marking a plane empty when only its way met the object put the top too low; marking an
  // out-of-reach plane empty put it below a bowl's rim.
  if (from == BackedOffFrom::kWay && Replan()) return AfterBackOff::kReplan;
  if (out_of_reach && config_.lean && !leaned_) {
    Again();
    return AfterBackOff::kLeanOut;
  }
  if (out_of_reach) {
    MarkUnreachable();
    return AfterBackOff::kUnreachable;
  }
  return AfterBackOff::kGiveUp;
}

Vec3 PlaneSweep::Outward(const Vec3& tip) const {
  const Eigen::Vector2d out = tip.head<2>() - SearchCentre();
  return out.norm() > 1e-6 ? Vec3(out.x(), out.y(), 0.0).normalized() : Vec3(Vec3::UnitZ());
}

}  // namespace tactus::explore
