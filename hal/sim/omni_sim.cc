#include "hal/sim/omni_sim.h"

#include <cmath>

namespace tactus::sim {

Status OmniSim::SetScript(const StylusWaypoint* waypoints, std::size_t count) {
  if (waypoints == nullptr || count == 0 || count > kMaxWaypoints) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(waypoints[i].t_s) || !waypoints[i].position.allFinite())
      return Status::kNotFinite;
    if (i > 0 && !(waypoints[i].t_s > waypoints[i - 1].t_s)) return Status::kInvalidArgument;
  }
  for (std::size_t i = 0; i < count; ++i) script_[i] = waypoints[i];
  script_count_ = count;
  replay_ = nullptr;
  replay_count_ = 0;
  started_ = false;
  return Status::kOk;
}

Status OmniSim::SetReplay(const hal::StylusSample* samples, std::size_t count) {
  if (samples == nullptr || count == 0) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < count; ++i) {
    if (!samples[i].position.allFinite() || !samples[i].orientation.coeffs().allFinite())
      return Status::kNotFinite;
    if (i > 0 && samples[i].timestamp_ns < samples[i - 1].timestamp_ns)
      return Status::kInvalidArgument;
  }
  replay_ = samples;
  replay_count_ = count;
  replay_index_ = 0;
  script_count_ = 0;
  started_ = false;
  return Status::kOk;
}

Status OmniSim::DoRead(std::uint64_t now_ns, hal::StylusSample& out) {
  if (replay_ != nullptr) {
    if (replay_index_ >= replay_count_) return Status::kNotEnoughData;
    if (replay_[replay_index_].timestamp_ns > now_ns) return Status::kBusy;
    // The newest sample due by now (a slow reader skips, as a real servo loop would).
    while (replay_index_ + 1 < replay_count_ && replay_[replay_index_ + 1].timestamp_ns <= now_ns)
      ++replay_index_;
    out = replay_[replay_index_++];
    return Status::kOk;
  }
  if (script_count_ == 0) return Status::kNotEnoughData;
  if (started_ && now_ns < next_ns_) return Status::kBusy;
  next_ns_ = now_ns + period_ns_;
  started_ = true;
  const double t = static_cast<double>(now_ns) * 1e-9;
  std::size_t k = 0;
  while (k + 1 < script_count_ && script_[k + 1].t_s <= t) ++k;
  const StylusWaypoint& a = script_[k];
  out = hal::StylusSample{};
  out.timestamp_ns = now_ns;
  out.grey = a.grey;
  out.white = a.white;
  if (k + 1 < script_count_ && t > a.t_s) {
    const StylusWaypoint& b = script_[k + 1];
    const double s = (t - a.t_s) / (b.t_s - a.t_s);
    out.position = a.position + s * (b.position - a.position);
  } else {
    out.position = a.position;
  }
  return Status::kOk;
}

void OmniSim::DoSetForce(std::uint64_t now_ns, const Vec3& force) {
  ++force_commands_;
  rendered_.timestamp_ns = now_ns;
  if (!force.allFinite()) {  // a real device would fault; the sim renders nothing
    rendered_.force = Vec3::Zero();
    rendered_.clipped = true;
    return;
  }
  const double n = force.norm();
  rendered_.clipped = n > kMaxForceN;
  rendered_.force = rendered_.clipped ? Vec3(force * (kMaxForceN / n)) : force;
}

}  // namespace tactus::sim
