// The simulated F/T sensor as an ATI Net CAN OEM device (REFERENCE.md section 3; ATI manual
// 9610-05-1030, "check"): it answers request frames on its base ID with the replies a real
// board sends, so that the real driver can run against the rig.
//
//   ID = (base << 4) | opcode, payloads big-endian.
//   0x0 strain gauges (request DLC 0): replies |0x0 = status, sg0, sg2, sg4 and |0x1 = sg1,
//       sg3, sg5 (int16)
//   0x2 calibration matrix row (request: 1 byte axis 0..5): replies |0x2, |0x3, |0x4, each two
//       float32 (the row's SG0/1, SG2/3, SG4/5 entries)
//   0x5 serial number (8 ASCII), 0x6 set active calibration (0..15, echoed), 0x7 counts per
//   unit (u32 force, u32 torque), 0x8 unit codes (force 2 = N, torque 3 = N*m), 0xC reset (no
//   reply), 0xD set the base ID (1 byte, 0..0x7F), 0xE set the bit rate (1 byte: 0 2 Mbit/s,
//   1 1M, 3 500k, 7 250k; other codes ignored), 0xF firmware version (u8 major, u8 minor,
//   u16 build). 0xD and 0xE send no reply ("check") and take effect at the next reset, as the
//   manual's "change, then reset" has it; the board keeps them across resets. As shipped it
//   runs at 250 kbit/s on base 0x20 (manual p.17). Firmware before 3.7 does not know 0x7 and
//   0x8 and ignores them, as the manual says.
//
// The wrench is M * SG / counts_per_unit. Here M = S (I + C): S scales each axis's range to
// 32000 gauge counts, C is a fixed few-percent cross-talk, so a driver that ignores the matrix
// reads visibly wrong values. Gauges beyond int16 clip and set status bits 15 (any error) and 1
// (the ADC's range: "check").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/can_frame.h"
#include "common/math.h"
#include "common/status.h"
#include "firmware/core/contact/wrench_noise.h"

namespace tactus::sim {

struct AtiNetCanConfig {
  std::uint8_t base = 0x20;  // IDs 0x200..0x20F
  Vec6 range = contact::WrenchNoise::Mini45Range();
  std::uint32_t counts_per_force = 1'000'000;   // counts per N
  std::uint32_t counts_per_torque = 1'000'000;  // counts per N*m
  const char* serial = "FT-SIM01";              // 8 characters
  std::uint8_t firmware_major = 3, firmware_minor = 7;
  std::uint16_t firmware_build = 7;
  std::uint8_t rate_code = 7;  // 0xE's code: 7 = 250 kbit/s, as shipped
};

// 0xE's codes and their bit rates (0 for a code the board does not know).
std::uint32_t AtiSimBitrateOfCode(std::uint8_t code);

using Mat6 = Eigen::Matrix<double, 6, 6>;

class AtiNetCanSim {
 public:
  explicit AtiNetCanSim(const AtiNetCanConfig& config = {});

  // The wrench the board measures now (from FtSensorSim) and its status word.
  void SetWrench(const Wrench& w, std::uint16_t status = 0) {
    wrench_ = w;
    status_ = status;
  }
  // One request frame; frames for other IDs, unknown opcodes or a wrong length are ignored
  // (as the board does). Returns the number of reply frames queued.
  int Handle(const CanFrame& request);
  // The next queued reply; false when none.
  bool PopReply(CanFrame& out);

  const Mat6& matrix() const { return matrix_; }  // per active calibration (one here)
  std::uint8_t active_calibration() const { return calibration_; }
  // The base ID and bit rate it runs at now (0xD and 0xE change them at the next reset).
  std::uint8_t base() const { return base_; }
  std::uint32_t bitrate() const { return AtiSimBitrateOfCode(rate_code_); }
  int resets() const { return resets_; }

 private:
  void Queue(std::uint8_t opcode, const std::uint8_t* data, std::uint8_t len);
  // Firmware before 3.7: no counts per unit (0x7), no units (0x8).
  bool Legacy() const {
    return config_.firmware_major < 3 ||
           (config_.firmware_major == 3 && config_.firmware_minor < 7);
  }

  AtiNetCanConfig config_;
  Mat6 matrix_;
  Wrench wrench_;
  std::uint16_t status_ = 0;
  std::uint8_t calibration_ = 0;
  std::uint8_t base_ = 0x20, pending_base_ = 0x20;
  std::uint8_t rate_code_ = 7, pending_rate_code_ = 7;
  int resets_ = 0;
  static constexpr std::size_t kQueue = 16;
  std::array<CanFrame, kQueue> queue_{};
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace tactus::sim
