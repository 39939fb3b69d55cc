#include "hal/drivers/ati_netcan.h"

#include <cmath>

namespace tactus::hal {
namespace {

constexpr std::uint8_t kOpGauges = 0x0, kOpGaugesB = 0x1, kOpMatrix = 0x2, kOpSerial = 0x5,
                       kOpCalibration = 0x6, kOpCounts = 0x7, kOpUnits = 0x8, kOpReset = 0xC,
                       kOpFirmware = 0xF;
// Start-up steps: 0 calibration, 1 serial, 2 firmware, 3 units, 4 counts, 5..10 matrix rows.
constexpr std::uint8_t kStepUnits = 3, kStepMatrix = 5, kSteps = 11;

std::int16_t GetI16(const std::uint8_t* p) { return static_cast<std::int16_t>(GetU16(p)); }

}  // namespace

Status AtiNetCanConfig::Validate() const {
  if (base > 0x7F || calibration > 15 || reply_timeout_ns == 0 || retries == 0 ||
      offline_after_missed_polls == 0 || max_resets_in_row == 0 || max_resets_in_row > 16 ||
      AtiForceUnitToNewton(legacy_force_unit) == 0.0 ||
      AtiTorqueUnitToNewtonMetre(legacy_torque_unit) == 0.0) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

double AtiForceUnitToNewton(std::uint8_t code) {
  switch (code) {
    case 1:
      return 4.4482216152605;  // lbf
    case 2:
      return 1.0;  // N
    case 3:
      return 4448.2216152605;  // klbf
    case 4:
      return 1000.0;  // kN
    case 5:
      return 9.80665;  // kgf
    case 6:
      return 0.00980665;  // gf
    default:
      return 0.0;
  }
}

double AtiTorqueUnitToNewtonMetre(std::uint8_t code) {
  switch (code) {
    case 1:
      return 0.1129848290276167;  // lbf-in
    case 2:
      return 1.3558179483314004;  // lbf-ft
    case 3:
      return 1.0;  // N*m
    case 4:
      return 0.001;  // N*mm
    case 5:
      return 0.0980665;  // kgf-cm
    case 6:
      return 1000.0;  // kN*m
    default:
      return 0.0;
  }
}

Status AtiDecodeGauges(const AtiNetCanInfo& info, std::uint8_t base, const CanFrame& first,
                       const CanFrame& second, Wrench& wrench, std::uint16_t& status) {
  const std::uint32_t id = std::uint32_t{base} << 4;
  if (first.id != (id | kOpGauges) || first.len != 8 || second.id != (id | kOpGaugesB) ||
      second.len != 6) {
    return Status::kCorrupt;
  }
  const double force_unit = AtiForceUnitToNewton(info.force_unit);
  const double torque_unit = AtiTorqueUnitToNewtonMetre(info.torque_unit);
  if (info.counts_per_force == 0 || info.counts_per_torque == 0 || force_unit == 0.0 ||
      torque_unit == 0.0) {
    return Status::kInvalidArgument;
  }
  status = GetU16(first.data.data());
  Vec6 sg;
  sg << GetI16(&first.data[2]), GetI16(&second.data[0]), GetI16(&first.data[4]),
      GetI16(&second.data[2]), GetI16(&first.data[6]), GetI16(&second.data[4]);
  Vec6 v = info.matrix * sg;
  v.head<3>() *= force_unit / double(info.counts_per_force);
  v.tail<3>() *= torque_unit / double(info.counts_per_torque);
  wrench = Wrench::FromVector(v);
  return v.allFinite() ? Status::kOk : Status::kNotFinite;
}

const char* AtiOfflineReasonName(AtiOfflineReason r) {
  switch (r) {
    case AtiOfflineReason::kNone:
      return "none";
    case AtiOfflineReason::kNoAnswer:
      return "no_answer";
    case AtiOfflineReason::kUnusableCalibration:
      return "unusable_calibration";
    case AtiOfflineReason::kPollsLost:
      return "polls_lost";
    case AtiOfflineReason::kCanErrors:
      return "can_errors";
  }
  return "none";
}

Status AtiNetCan::GoOffline(AtiOfflineReason reason) {
  stage_ = Stage::kOffline;
  offline_reason_ = reason;
  outstanding_ = false;
  return Status::kOffline;
}

Status AtiNetCan::Start(std::uint64_t now_ns) {
  if (config_.Validate() != Status::kOk) return Status::kInvalidArgument;
  // A start from outside (not the restart after a reset) forgets the resets in a row.
  if (stage_ != Stage::kSettling) resets_in_row_ = 0;
  offline_reason_ = AtiOfflineReason::kNone;
  info_ = AtiNetCanInfo{};
  stage_ = Stage::kStartup;
  step_ = 0;
  attempts_ = 0;
  outstanding_ = false;
  missed_in_row_ = 0;
  SendStartupRequest(now_ns);
  return Status::kOk;
}

bool AtiBitrateCode(std::uint32_t bitrate, std::uint8_t& code) {
  switch (bitrate) {
    case 2'000'000:
      code = 0;
      return true;
    case 1'000'000:
      code = 1;
      return true;
    case 500'000:
      code = 3;
      return true;
    case 250'000:
      code = 7;
      return true;
    default:
      return false;
  }
}

CanFrame AtiRequest(std::uint8_t base, std::uint8_t opcode, const std::uint8_t* data,
                    std::uint8_t len) {
  CanFrame f;
  f.id = (std::uint32_t{base} << 4) | opcode;
  f.len = len > 8 ? 8 : len;
  for (std::uint8_t i = 0; i < f.len; ++i) f.data[i] = data[i];
  return f;
}

bool AtiNetCan::SendRequest(std::uint8_t opcode, const std::uint8_t* data, std::uint8_t len) {
  const CanFrame f = AtiRequest(config_.base, opcode, data, len);
  if (bus_.Send(f) != Status::kOk) {
    ++counters_.send_busy;
    return false;
  }
  return true;
}

void AtiNetCan::SendStartupRequest(std::uint64_t now_ns) {
  std::uint8_t d[1] = {0};
  parts_ = 0;
  sent_ns_ = now_ns;  // a refused send times out and is retried like a lost reply
  ++attempts_;
  outstanding_ = true;
  switch (step_) {
    case 0:
      d[0] = config_.calibration;
      SendRequest(kOpCalibration, d, 1);
      break;
    case 1:
      SendRequest(kOpSerial, d, 0);
      break;
    case 2:
      SendRequest(kOpFirmware, d, 0);
      break;
    case 3:
      SendRequest(kOpUnits, d, 0);
      break;
    case 4:
      SendRequest(kOpCounts, d, 0);
      break;
    default:
      d[0] = static_cast<std::uint8_t>(step_ - kStepMatrix);
      SendRequest(kOpMatrix, d, 1);
      break;
  }
}

// True when `f` completes the current start-up request.
bool AtiNetCan::TakeStartupReply(const CanFrame& f) {
  const auto op = static_cast<std::uint8_t>(f.id & 0xF);
  const std::uint8_t* d = f.data.data();
  auto malformed = [&] {
    ++counters_.malformed;
    return false;
  };
  switch (step_) {
    case 0:
      if (op != kOpCalibration) return false;
      if (f.len != 1 || d[0] != config_.calibration) return malformed();
      return true;
    case 1:
      if (op != kOpSerial) return false;
      if (f.len != 8) return malformed();
      for (int i = 0; i < 8; ++i) {
        const char c = static_cast<char>(d[i]);
        info_.serial[static_cast<std::size_t>(i)] = (c >= 0x20 && c < 0x7F) ? c : '\0';
      }
      info_.serial[8] = '\0';
      return true;
    case 2:
      if (op != kOpFirmware) return false;
      if (f.len != 4) return malformed();
      info_.firmware_major = d[0];
      info_.firmware_minor = d[1];
      info_.firmware_build = GetU16(d + 2);
      info_.legacy = d[0] < kAtiCountsFirmwareMajor ||
                     (d[0] == kAtiCountsFirmwareMajor && d[1] < kAtiCountsFirmwareMinor);
      if (info_.legacy) {
        info_.force_unit = config_.legacy_force_unit;
        info_.torque_unit = config_.legacy_torque_unit;
        info_.counts_per_force = kAtiLegacyCounts;
        info_.counts_per_torque = kAtiLegacyCounts;
      }
      return true;
    case 3:
      if (op != kOpUnits) return false;
      if (f.len != 2) return malformed();
      info_.force_unit = d[0];
      info_.torque_unit = d[1];
      return true;
    case 4:
      if (op != kOpCounts) return false;
      if (f.len != 8) return malformed();
      info_.counts_per_force = GetU32(d);
      info_.counts_per_torque = GetU32(d + 4);
      return true;
    default: {
      if (op < kOpMatrix || op > kOpMatrix + 2) return false;
      if (f.len != 8) return malformed();
      const int row = step_ - kStepMatrix, part = op - kOpMatrix;
      info_.matrix(row, 2 * part) = double(GetF32(d));
      info_.matrix(row, 2 * part + 1) = double(GetF32(d + 4));
      parts_ = static_cast<std::uint8_t>(parts_ | (1U << part));
      return parts_ == 0x7;
    }
  }
}

Status AtiNetCan::StepStartup(std::uint64_t now_ns) {
  CanFrame f;
  while (bus_.Receive(f) == Status::kOk) {
    if ((f.id >> 4) != config_.base || !outstanding_) continue;
    if (!TakeStartupReply(f)) continue;
    outstanding_ = false;
    attempts_ = 0;
    ++step_;
    if (step_ == kStepUnits && info_.legacy) step_ = kStepMatrix;  // it cannot answer them
    if (step_ == kSteps) {
      const bool usable = AtiForceUnitToNewton(info_.force_unit) != 0.0 &&
                          AtiTorqueUnitToNewtonMetre(info_.torque_unit) != 0.0 &&
                          info_.counts_per_force != 0 && info_.counts_per_torque != 0 &&
                          info_.matrix.allFinite() && info_.matrix.lpNorm<Eigen::Infinity>() > 0.0;
      if (!usable) {
        GoOffline(AtiOfflineReason::kUnusableCalibration);
        return Status::kInvalidArgument;
      }
      stage_ = Stage::kRunning;
      missed_in_row_ = 0;
      SendRequest(kOpGauges, nullptr, 0);
      sent_ns_ = now_ns;
      outstanding_ = true;
      parts_ = 0;
      return Status::kBusy;
    }
    SendStartupRequest(now_ns);
  }
  if (outstanding_ && now_ns - sent_ns_ >= config_.reply_timeout_ns) {
    if (attempts_ >= config_.retries) return GoOffline(AtiOfflineReason::kNoAnswer);
    SendStartupRequest(now_ns);
  }
  return Status::kBusy;
}

void AtiNetCan::Reset(std::uint64_t now_ns) {
  if (resets_in_row_ >= config_.max_resets_in_row) {
    GoOffline(AtiOfflineReason::kCanErrors);
    return;
  }
  ++resets_in_row_;
  ++counters_.resets;
  settle_ns_ = config_.reset_settle_ns << (resets_in_row_ - 1);  // 1, 2, 4 ... times
  SendRequest(kOpReset, nullptr, 0);
  stage_ = Stage::kSettling;
  sent_ns_ = now_ns;
  outstanding_ = false;
}

Status AtiNetCan::StepRunning(std::uint64_t now_ns, FtSample& out) {
  CanFrame f;
  bool complete = false;
  while (bus_.Receive(f) == Status::kOk) {
    if ((f.id >> 4) != config_.base || !outstanding_) continue;
    const auto op = static_cast<std::uint8_t>(f.id & 0xF);
    if (op == kOpGauges) {
      gauge_a_ = f;
      parts_ = static_cast<std::uint8_t>(parts_ | 1U);
    } else if (op == kOpGaugesB) {
      gauge_b_ = f;
      parts_ = static_cast<std::uint8_t>(parts_ | 2U);
    }
    if (parts_ == 3) {
      complete = true;
      break;
    }
  }
  if (!complete) {
    if (outstanding_ && now_ns - sent_ns_ >= config_.reply_timeout_ns) {
      ++counters_.missed_polls;
      if (++missed_in_row_ >= config_.offline_after_missed_polls)
        return GoOffline(AtiOfflineReason::kPollsLost);
      parts_ = 0;
      sent_ns_ = now_ns;
      SendRequest(kOpGauges, nullptr, 0);
    }
    return Status::kBusy;
  }
  outstanding_ = false;
  parts_ = 0;
  Wrench w;
  std::uint16_t status = 0;
  const Status decoded = AtiDecodeGauges(info_, config_.base, gauge_a_, gauge_b_, w, status);
  // The next poll goes out now whatever this one held.
  sent_ns_ = now_ns;
  outstanding_ = true;
  SendRequest(kOpGauges, nullptr, 0);
  if (decoded == Status::kCorrupt) {
    ++counters_.malformed;
    return Status::kBusy;
  }
  missed_in_row_ = 0;
  last_status_ = status;
  if ((status & kAtiCriticalBits) == 0 && (status & kAtiCanErrorBit) != 0) {
    Reset(now_ns);
    return offline() ? Status::kOffline : Status::kBusy;
  }
  if ((status & kAtiCanErrorBit) == 0) resets_in_row_ = 0;
  if ((status & kAtiWatchdogBit) != 0) ++counters_.watchdog;
  if ((status & kAtiInvalidConfigBit) != 0) ++counters_.invalid_config;
  out.timestamp_ns = now_ns;
  out.raw = w;
  out.device_status = (status & kAtiCriticalBits) != 0 ? status : std::uint16_t{0};
  out.device_notice = static_cast<std::uint16_t>(
      ((status & kAtiWatchdogBit) != 0 ? kFtNoticeWatchdogReset : 0) |
      ((status & kAtiInvalidConfigBit) != 0 ? kFtNoticeInvalidConfig : 0));
  if (out.device_status != 0) ++counters_.critical;
  ++counters_.samples;
  return decoded;  // kOk, or kNotFinite for gauges the matrix turns into garbage
}

Status AtiNetCan::DoRead(std::uint64_t now_ns, FtSample& out) {
  switch (stage_) {
    case Stage::kIdle:
      return Status::kBusy;
    case Stage::kStartup:
      return StepStartup(now_ns);
    case Stage::kRunning:
      return StepRunning(now_ns, out);
    case Stage::kSettling:
      if (now_ns - sent_ns_ >= settle_ns_) {
        CanFrame drain;
        while (bus_.Receive(drain) == Status::kOk) {
        }
        Start(now_ns);
      }
      return Status::kBusy;
    case Stage::kOffline:
      return Status::kOffline;
  }
  return Status::kOffline;
}

}  // namespace tactus::hal
