#include "firmware/core/explore/escape.h"

#include <cmath>

namespace tactus::explore {

Status Escape::Configure(const EscapeConfig& config) {
  const double values[] = {config.distance, config.path_spacing, config.force_setpoint_n};
  for (double v : values) {
    if (!std::isfinite(v)) return Status::kNotFinite;
    if (!(v > 0.0)) return Status::kInvalidArgument;
  }
  if (config.max_escapes < 1) return Status::kInvalidArgument;
  config_ = config;
  path_.SetSpacing(config.path_spacing);
  return Status::kOk;
}

void Escape::Reset() {
  path_.Reset();
  failed_ = 0;
  total_ = 0;
}

Escape::Start Escape::Begin(const Waypoint& commanded, double force_n, bool again) {
  if (path_.size() == 0) {
    return ++failed_ > config_.max_escapes ? Start::kTrapped : Start::kNoPath;
  }
  if (again && ++failed_ >= config_.max_escapes) return Start::kTrapped;
  if (!again) {
    ++total_;
    point_ = NextPoint(-1, commanded);
    travel_ = 0.0;
  }
  leg_s_ = 0.0;
  force_ = force_n;
  last_ = commanded.position;
  return Start::kEscaping;
}

int Escape::NextPoint(int from, const Waypoint& commanded) const {
  const int n = path_.size();
  if (from + 1 >= n) return n - 1;
  const Waypoint& first = from < 0 ? commanded : path_.Newest(from);
  const Vec3 start = first.position;
  int best = from + 1;
  for (int j = from + 2; j < n; ++j) {
    if ((path_.Newest(j).tilt - first.tilt).norm() > kTiltStraightness) break;
    const Vec3 end = path_.Newest(j).position;
    const Vec3 d = end - start;
    const double len = d.norm();
    bool straight = true;
    for (int k = from + 1; k < j && straight; ++k) {
      const Vec3 p = path_.Newest(k).position - start;
      const double along = len > 0.0 ? p.dot(d) / len : 0.0;
      straight = (p - (len > 0.0 ? along / len : 0.0) * d).norm() <= kStraightness;
    }
    if (!straight) break;
    best = j;
  }
  return best;
}

Escape::Progress Escape::Update(const Waypoint& commanded, bool at_rest, bool in_contact,
                                double force_n, double dt) {
  travel_ += (commanded.position - last_).norm();
  last_ = commanded.position;
  // Into something again, on a path that was free: another escape, further back.
  if (in_contact &&
      force_n > std::fmax(2.0 * config_.force_setpoint_n, force_ + config_.force_setpoint_n)) {
    return Progress::kBlocked;
  }
  leg_s_ += dt;
  if (leg_s_ > kLegTimeoutS) return Progress::kBlocked;  // held back on a free path
  if ((commanded.position - Target()).norm() > 1e-6 ||
      (commanded.tilt - TargetPose().tilt).norm() > 1e-6 || !at_rest)
    return Progress::kMoving;
  const bool last = point_ >= path_.size() - 1;
  if ((travel_ < config_.distance || in_contact) && !last) {
    point_ = NextPoint(point_, commanded);
    leg_s_ = 0.0;
    return Progress::kMoving;
  }
  failed_ = 0;
  return Progress::kOut;
}

}  // namespace tactus::explore
