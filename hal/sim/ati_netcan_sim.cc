#include "hal/sim/ati_netcan_sim.h"

#include <cmath>

namespace tactus::sim {

std::uint32_t AtiSimBitrateOfCode(std::uint8_t code) {
  switch (code) {
    case 0:
      return 2'000'000;
    case 1:
      return 1'000'000;
    case 3:
      return 500'000;
    case 7:
      return 250'000;
    default:
      return 0;
  }
}

AtiNetCanSim::AtiNetCanSim(const AtiNetCanConfig& config)
    : config_(config),
      base_(config.base),
      pending_base_(config.base),
      rate_code_(config.rate_code),
      pending_rate_code_(config.rate_code) {
  Mat6 crosstalk = Mat6::Identity();
  // A fixed, well-conditioned cross-talk of a few percent.
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      if (r != c) crosstalk(r, c) = 0.01 * static_cast<double>(((r * 7 + c * 3) % 5) - 2);
    }
  }
  Vec6 scale;
  for (int i = 0; i < 6; ++i) {
    const double cpu = i < 3 ? config.counts_per_force : config.counts_per_torque;
    scale(i) = cpu * config.range(i) / 32000.0;
  }
  matrix_ = scale.asDiagonal() * crosstalk;
  // The float32 matrix is what the board sends: invert that one.
  matrix_ = matrix_.cast<float>().cast<double>();
}

void AtiNetCanSim::Queue(std::uint8_t opcode, const std::uint8_t* data, std::uint8_t len) {
  if (size_ == kQueue) return;  // a real bus would drop it too
  CanFrame& f = queue_[(head_ + size_) % kQueue];
  f.id = (std::uint32_t{base_} << 4) | opcode;
  f.len = len;
  f.data.fill(0);
  for (std::uint8_t i = 0; i < len; ++i) f.data[i] = data[i];
  ++size_;
}

bool AtiNetCanSim::PopReply(CanFrame& out) {
  if (size_ == 0) return false;
  out = queue_[head_];
  head_ = (head_ + 1) % kQueue;
  --size_;
  return true;
}

int AtiNetCanSim::Handle(const CanFrame& request) {
  if ((request.id >> 4) != base_) return 0;
  const auto opcode = static_cast<std::uint8_t>(request.id & 0xF);
  std::uint8_t d[8] = {};
  const std::size_t before = size_;
  switch (opcode) {
    case 0x0: {
      if (request.len != 0) return 0;
      Vec6 counts = wrench_.AsVector();
      counts.head<3>() *= config_.counts_per_force;
      counts.tail<3>() *= config_.counts_per_torque;
      // M sg = counts by Jacobi iteration (M is diagonally dominant: no heap, no LU).
      Vec6 sg = counts.cwiseQuotient(matrix_.diagonal());
      for (int it = 0; it < 60; ++it) {
        sg += (counts - matrix_ * sg).cwiseQuotient(matrix_.diagonal());
      }
      std::int16_t g[6];
      std::uint16_t status = status_;
      for (int i = 0; i < 6; ++i) {
        double v = std::round(sg(i));
        if (!std::isfinite(v) || v > 32767.0 || v < -32768.0) {
          status |= 0x8002;
          v = std::isfinite(v) ? std::fmax(-32768.0, std::fmin(32767.0, v)) : 0.0;
        }
        g[i] = static_cast<std::int16_t>(v);
      }
      if (status_ != 0) status |= 0x8000;
      PutU16(d, status);
      PutU16(d + 2, static_cast<std::uint16_t>(g[0]));
      PutU16(d + 4, static_cast<std::uint16_t>(g[2]));
      PutU16(d + 6, static_cast<std::uint16_t>(g[4]));
      Queue(0x0, d, 8);
      PutU16(d, static_cast<std::uint16_t>(g[1]));
      PutU16(d + 2, static_cast<std::uint16_t>(g[3]));
      PutU16(d + 4, static_cast<std::uint16_t>(g[5]));
      Queue(0x1, d, 6);
      break;
    }
    case 0x2: {
      if (request.len != 1 || request.data[0] > 5) return 0;
      const int row = request.data[0];
      for (int k = 0; k < 3; ++k) {
        PutF32(d, static_cast<float>(matrix_(row, 2 * k)));
        PutF32(d + 4, static_cast<float>(matrix_(row, 2 * k + 1)));
        Queue(static_cast<std::uint8_t>(0x2 + k), d, 8);
      }
      break;
    }
    case 0x5:
      for (int i = 0; i < 8; ++i) {
        d[i] = static_cast<std::uint8_t>(config_.serial[i] == '\0' ? ' ' : config_.serial[i]);
        if (config_.serial[i] == '\0') break;
      }
      Queue(0x5, d, 8);
      break;
    case 0x6:
      if (request.len != 1 || request.data[0] > 15) return 0;
      calibration_ = request.data[0];
      d[0] = calibration_;
      Queue(0x6, d, 1);
      break;
    case 0x7:
      if (Legacy()) return 0;
      PutU32(d, config_.counts_per_force);
      PutU32(d + 4, config_.counts_per_torque);
      Queue(0x7, d, 8);
      break;
    case 0x8:
      if (Legacy()) return 0;
      d[0] = 2;  // N
      d[1] = 3;  // N*m
      Queue(0x8, d, 2);
      break;
    case 0xC:
      calibration_ = 0;
      base_ = pending_base_;
      rate_code_ = pending_rate_code_;
      ++resets_;
      break;
    case 0xD:
      if (request.len != 1 || request.data[0] > 0x7F) return 0;
      pending_base_ = request.data[0];
      break;
    case 0xE:
      if (request.len != 1 || AtiSimBitrateOfCode(request.data[0]) == 0) return 0;
      pending_rate_code_ = request.data[0];
      break;
    case 0xF:
      d[0] = config_.firmware_major;
      d[1] = config_.firmware_minor;
      PutU16(d + 2, config_.firmware_build);
      Queue(0xF, d, 4);
      break;
    default:
      return 0;
  }
  return static_cast<int>(size_ - before);
}

}  // namespace tactus::sim
