#include "hal/drivers/omni_bridge.h"

namespace tactus::hal {

Status OmniBridge::DoRead(std::uint64_t now_ns, StylusSample& out) {
  bool fresh = false;
  std::size_t n = 0;
  omni::StylusDatagram d, newest;
  while (port_.Receive(buffer_.data(), buffer_.size(), n) == Status::kOk) {
    if (omni::DecodeStylus(buffer_.data(), n, d) != Status::kOk) {
      ++counters_.malformed;
      continue;
    }
    // Sequence numbers wrap: "older" is within half the range behind.
    if (have_ && static_cast<std::int32_t>(d.sequence - last_sequence_) <= 0) {
      ++counters_.out_of_order;
      continue;
    }
    ++counters_.received;
    have_ = true;
    last_sequence_ = d.sequence;
    last_rx_ns_ = now_ns;
    newest = d;
    fresh = true;
  }
  if (!fresh) return Status::kBusy;
  out.timestamp_ns = now_ns;
  out.position =
      Vec3(double(newest.position[0]), double(newest.position[1]), double(newest.position[2]));
  out.orientation = Quat(double(newest.orientation[0]), double(newest.orientation[1]),
                         double(newest.orientation[2]), double(newest.orientation[3]))
                        .normalized();
  out.grey = newest.grey;
  out.white = newest.white;
  return Status::kOk;
}

void OmniBridge::DoSetForce(std::uint64_t now_ns, const Vec3& force) {
  omni::ForceDatagram d;
  d.sequence = ++sent_sequence_;
  d.stylus_sequence = last_sequence_;
  const bool usable = !stale(now_ns) && force.allFinite();
  if (usable) {
    Vec3 f = force;
    const double norm = f.norm();
    if (norm > max_force_n_) f *= max_force_n_ / norm;
    d.enabled = true;
    for (int i = 0; i < 3; ++i) d.force[i] = static_cast<float>(f(i));
  } else {
    ++counters_.stale_zeroed;
  }
  omni::EncodeForce(d, buffer_.data());
  if (port_.Send(buffer_.data(), omni::kForceBytes) == Status::kOk) ++counters_.sent;
}

Status OmniBridgePeer::Servo(std::uint64_t now_ns, omni::StylusDatagram stylus) {
  std::size_t n = 0;
  omni::ForceDatagram f;
  while (port_.Receive(buffer_.data(), buffer_.size(), n) == Status::kOk) {
    if (omni::DecodeForce(buffer_.data(), n, f) != Status::kOk) {
      ++malformed_;
      continue;
    }
    last_ = f;
    have_ = true;
    last_rx_ns_ = now_ns;
  }
  stylus.sequence = ++sequence_;
  omni::EncodeStylus(stylus, buffer_.data());
  return port_.Send(buffer_.data(), omni::kStylusBytes);
}

Vec3 OmniBridgePeer::Rendered(std::uint64_t now_ns) const {
  if (!have_ || !last_.enabled || now_ns - last_rx_ns_ > stale_ns_) return Vec3::Zero();
  return Vec3(double(last_.force[0]), double(last_.force[1]), double(last_.force[2]));
}

}  // namespace tactus::hal
