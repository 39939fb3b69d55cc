// The ATI Net CAN OEM F/T board (REFERENCE.md section 3; ATI manual 9610-05-1030) as an
// hal::FtSensor over any hal::CanBus. Heap-free and OS-free: the same code runs in
// tactus-fw on Linux (SocketCAN) and on the co-processor.
//
// Start-up (Start, then Read until it stops saying kBusy): set the active calibration
// (0x6, echoed), then read the serial number (0x5), firmware version (0xF), unit codes
// (0x8), counts per unit (0x7) and the six calibration-matrix rows (0x2, three replies
// each). Each request is retried `retries` times after `reply_timeout_ns`; a board that
// never answers leaves the driver kOffline. Firmware before 3.7 answers neither 0x7 nor 0x8
// (the manual): for such a board the driver asks for neither and takes 1,000,000 counts per
// unit and the configuration's units (legacy_force_unit, legacy_torque_unit), and says so in
// info().legacy.
//
// Running: each Read collects the two strain-gauge replies (ID|0x0 status, sg0, sg2, sg4;
// ID|0x1 sg1, sg3, sg5) to the previous poll and sends the next poll (request 0x0, DLC 0),
// so a sample is one poll old. wrench = unit * (M * SG) / counts_per_unit, in N and N*m.
//
// Status word: bits 1-7, 11, 12 are critical (ADC, ground, supply, calibration, EEPROM,
// temperature). A sample with any of them is returned with that word in device_status,
// which the controller's supervisor latches as a sensor fault. Bit 14 (CAN bus error)
// alone discards the sample, resets the board (0xC) and runs the start-up again, each
// reset in a row waiting twice as long before it (100, 200, 400 ms); past
// max_resets_in_row without a clean sample between (a bus that stays noisy) the driver goes
// offline with its own reason instead of resetting without end. Bits 0 (the board's
// watchdog reset it: the manual says to replace the board) and 8 (an invalid configuration)
// are not critical: counted, and kept in last_status().
#pragma once

#include <array>
#include <cstdint>

#include "common/can_frame.h"
#include "common/math.h"
#include "common/status.h"
#include "hal/can_bus.h"
#include "hal/ft_sensor.h"

namespace tactus::hal {

struct AtiNetCanConfig {
  std::uint8_t base = 0x20;                       // IDs (base << 4) | opcode: 0x200..0x20F
  std::uint8_t calibration = 0;                   // active calibration, 0..15
  std::uint64_t reply_timeout_ns = 20'000'000;    // per request at start-up, and per poll
  std::uint32_t retries = 3;                      // start-up requests, each
  std::uint32_t offline_after_missed_polls = 10;  // consecutive unanswered polls
  std::uint64_t reset_settle_ns = 100'000'000;    // after a reset, before start-up again
  std::uint32_t max_resets_in_row = 3;            // CAN-error resets without a clean sample
  // A board with firmware before 3.7 cannot report its units: the ones its calibration
  // was made in (the sensor's calibration sheet), codes as for opcode 0x8.
  std::uint8_t legacy_force_unit = 2;   // N
  std::uint8_t legacy_torque_unit = 3;  // N*m
  Status Validate() const;
};

// What the board said about itself at start-up.
struct AtiNetCanInfo {
  std::array<char, 9> serial{};  // 8 ASCII characters and a terminator
  std::uint8_t firmware_major = 0, firmware_minor = 0;
  std::uint16_t firmware_build = 0;
  std::uint8_t force_unit = 0, torque_unit = 0;  // the board's codes (2 N, 3 N*m, ...)
  std::uint32_t counts_per_force = 0, counts_per_torque = 0;
  Mat6 matrix = Mat6::Zero();  // row per axis (Fx..Tz), column per gauge
  // Firmware before 3.7: units from the configuration, kAtiLegacyCounts counts per unit.
  bool legacy = false;
};

// Firmware before this answers neither 0x7 nor 0x8; its counts per unit (the manual).
inline constexpr std::uint8_t kAtiCountsFirmwareMajor = 3, kAtiCountsFirmwareMinor = 7;
inline constexpr std::uint32_t kAtiLegacyCounts = 1'000'000;

struct AtiNetCanCounters {
  std::uint32_t samples = 0;
  std::uint32_t missed_polls = 0;    // polls without both replies within the timeout
  std::uint32_t malformed = 0;       // frames on our IDs with a wrong length or content
  std::uint32_t resets = 0;          // after a CAN-bus-error status
  std::uint32_t critical = 0;        // samples carrying critical status bits
  std::uint32_t send_busy = 0;       // requests the bus refused (queue full)
  std::uint32_t watchdog = 0;        // samples with status bit 0 (a watchdog reset)
  std::uint32_t invalid_config = 0;  // samples with status bit 8
};

// Why the driver went offline.
enum class AtiOfflineReason : std::uint8_t {
  kNone,
  kNoAnswer,             // a start-up request unanswered after its retries
  kUnusableCalibration,  // zero counts, an unknown unit, or an empty matrix
  kPollsLost,            // offline_after_missed_polls polls in a row unanswered
  kCanErrors,            // status bit 14 past max_resets_in_row resets in a row
};
const char* AtiOfflineReasonName(AtiOfflineReason r);

// Status word bits (ATI manual).
inline constexpr std::uint16_t kAtiCriticalBits = 0x18FE;      // bits 1-7, 11, 12
inline constexpr std::uint16_t kAtiCanErrorBit = 0x4000;       // bit 14
inline constexpr std::uint16_t kAtiWatchdogBit = 0x0001;       // bit 0: reset by its watchdog
inline constexpr std::uint16_t kAtiInvalidConfigBit = 0x0100;  // bit 8
inline constexpr std::uint16_t kAtiAnyErrorBit = 0x8000;       // bit 15

// SI factor of a unit code (force: 1 lbf, 2 N, 3 klbf, 4 kN, 5 kgf, 6 gf; torque: 1 lbf-in,
// 2 lbf-ft, 3 N*m, 4 N*mm, 5 kgf-cm, 6 kN*m); 0 for an unknown code.
double AtiForceUnitToNewton(std::uint8_t code);
double AtiTorqueUnitToNewtonMetre(std::uint8_t code);

// The wrench from one pair of gauge replies: status and gauges decoded big-endian, then
// unit * M * SG / counts. kCorrupt for a wrong ID or length; kInvalidArgument when `info`
// has zero counts or an unknown unit.
Status AtiDecodeGauges(const AtiNetCanInfo& info, std::uint8_t base, const CanFrame& first,
                       const CanFrame& second, Wrench& wrench, std::uint16_t& status);

// The board's set-up (the manual: change, then reset with 0xC; the board keeps them).
inline constexpr std::uint8_t kAtiOpReset = 0xC, kAtiOpSetBase = 0xD, kAtiOpSetBitrate = 0xE;
inline constexpr std::uint8_t kAtiMaxBase = 0x7F;  // 11-bit IDs: (base << 4) | opcode
// 0xE's code for a bit rate: 2,000,000 0, 1,000,000 1, 500,000 3, 250,000 7; false for
// any other rate.
bool AtiBitrateCode(std::uint32_t bitrate, std::uint8_t& code);
// A request frame to the board at `base` (len up to 8).
CanFrame AtiRequest(std::uint8_t base, std::uint8_t opcode, const std::uint8_t* data,
                    std::uint8_t len);

class AtiNetCan final : public FtSensor {
 public:
  AtiNetCan(CanBus& bus, const AtiNetCanConfig& config) : bus_(bus), config_(config) {}

  // Begins (or restarts) the start-up sequence. kInvalidArgument for a bad configuration.
  Status Start(std::uint64_t now_ns);
  bool ready() const { return stage_ == Stage::kRunning; }
  bool offline() const { return stage_ == Stage::kOffline; }
  AtiOfflineReason offline_reason() const { return offline_reason_; }
  // The status word of the last gauge reply (every bit, critical or not).
  std::uint16_t last_status() const { return last_status_; }
  const AtiNetCanInfo& info() const { return info_; }
  const AtiNetCanCounters& counters() const { return counters_; }

 private:
  enum class Stage : std::uint8_t { kIdle, kStartup, kRunning, kSettling, kOffline };
  // kOk with a new sample; kBusy: none this call (start-up, or the replies are not in
  // yet); kOffline: the board does not answer.
  Status DoRead(std::uint64_t now_ns, FtSample& out) override;
  Status StepStartup(std::uint64_t now_ns);
  Status StepRunning(std::uint64_t now_ns, FtSample& out);
  bool SendRequest(std::uint8_t opcode, const std::uint8_t* data, std::uint8_t len);
  void SendStartupRequest(std::uint64_t now_ns);
  bool TakeStartupReply(const CanFrame& f);
  void Reset(std::uint64_t now_ns);
  Status GoOffline(AtiOfflineReason reason);

  CanBus& bus_;
  AtiNetCanConfig config_;
  AtiNetCanInfo info_;
  AtiNetCanCounters counters_;
  Stage stage_ = Stage::kIdle;
  std::uint8_t step_ = 0;   // start-up request index
  std::uint8_t parts_ = 0;  // replies of the current request received (bit per part)
  std::uint32_t attempts_ = 0;
  std::uint64_t sent_ns_ = 0;  // when the outstanding request went out
  bool outstanding_ = false;
  std::uint32_t missed_in_row_ = 0;
  std::uint32_t resets_in_row_ = 0;  // CAN-error resets since the last clean sample
  std::uint64_t settle_ns_ = 0;      // this reset's wait
  AtiOfflineReason offline_reason_ = AtiOfflineReason::kNone;
  std::uint16_t last_status_ = 0;
  CanFrame gauge_a_, gauge_b_;
};

}  // namespace tactus::hal
