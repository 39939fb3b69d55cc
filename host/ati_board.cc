#include "host/ati_board.h"

#include <cstdio>

#include "hal/drivers/ati_netcan.h"

namespace tactus::host {
namespace {

constexpr std::uint64_t kStartupLimitNs = 2'000'000'000;  // the driver's start-up, at most
constexpr std::uint64_t kResetWaitNs = 300'000'000;       // after 0xC, before asking again

std::string Hex(unsigned v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%02X", v);
  return b;
}

// Starts the driver at `base` and reads until it runs or gives up.
bool Identify(hal::CanBus& bus, std::uint8_t base, std::uint8_t calibration, const AtiTick& tick,
              hal::AtiNetCanInfo& info, std::uint16_t& status, std::string& why) {
  hal::AtiNetCanConfig config;
  config.base = base;
  config.calibration = calibration;
  hal::AtiNetCan driver(bus, config);
  const std::uint64_t t0 = tick();
  if (driver.Start(t0) != Status::kOk) {
    why = "the driver's configuration is invalid";
    return false;
  }
  hal::FtSample sample;
  for (std::uint64_t now = t0; now - t0 < kStartupLimitNs; now = tick()) {
    if (driver.Read(now, sample) == Status::kOk) {
      info = driver.info();
      status = driver.last_status();
      return true;
    }
    if (driver.offline()) break;
  }
  why = driver.offline() ? hal::AtiOfflineReasonName(driver.offline_reason()) : "no sample";
  return false;
}

std::string Describe(const hal::AtiNetCanInfo& info, std::uint16_t status) {
  char line[256];
  std::string out;
  std::snprintf(
      line, sizeof line, "serial %s, firmware %u.%u build %u%s\n",
      info.serial[0] != '\0' ? info.serial.data() : "(none)", unsigned{info.firmware_major},
      unsigned{info.firmware_minor}, unsigned{info.firmware_build},
      info.legacy ? " (before 3.7: 1,000,000 counts per unit, the configured units)" : "");
  out += line;
  std::snprintf(line, sizeof line,
                "units: force code %u, torque code %u; counts per unit %u (force), %u (torque)\n",
                unsigned{info.force_unit}, unsigned{info.torque_unit}, info.counts_per_force,
                info.counts_per_torque);
  out += line;
  std::snprintf(line, sizeof line, "calibration matrix diagonal: %.6g %.6g %.6g %.6g %.6g %.6g\n",
                info.matrix(0, 0), info.matrix(1, 1), info.matrix(2, 2), info.matrix(3, 3),
                info.matrix(4, 4), info.matrix(5, 5));
  out += line;
  std::snprintf(line, sizeof line, "status word 0x%04X%s\n", unsigned{status},
                status == 0 ? " (no error)"
                : (status & hal::kAtiWatchdogBit) != 0
                    ? " (bit 0: reset by its watchdog; the manual says replace the board)"
                    : "");
  out += line;
  return out;
}

// Why the plan itself cannot be ("" when it can); `rate_code` the new rate's opcode.
std::string PlanProblem(const AtiBoardPlan& plan, std::uint8_t& rate_code) {
  if (plan.set_bitrate != 0 && !hal::AtiBitrateCode(plan.set_bitrate, rate_code))
    return "the board runs at 2000000, 1000000, 500000 or 250000 bit/s, not " +
           std::to_string(plan.set_bitrate);
  if (plan.set_base > hal::kAtiMaxBase)
    return "a base ID is 0 to 127 (0x7F), not " + std::to_string(plan.set_base);
  if (plan.base > hal::kAtiMaxBase || plan.calibration > 15)
    return "the base ID is 0 to 127 and the calibration 0 to 15";
  return "";
}

}  // namespace

std::string RunAtiBoard(hal::CanBus& bus, const AtiBoardPlan& plan, const AtiTick& tick,
                        AtiBoardOutcome& outcome) {
  outcome = AtiBoardOutcome();
  std::uint8_t rate_code = 0;
  std::string refused = PlanProblem(plan, rate_code);
  if (!refused.empty()) {
    outcome.refused = true;
    return refused;
  }

  hal::AtiNetCanInfo info;
  std::uint16_t status = 0;
  std::string why;
  const std::string ids =
      Hex(plan.base) + " (IDs " + Hex(plan.base * 16u) + ".." + Hex(plan.base * 16u + 15u) + ")";
  if (!Identify(bus, plan.base, plan.calibration, tick, info, status, why)) {
    return "no ATI board answered at base " + ids + " (" + why +
           "): check the interface's bit rate (a board as it ships runs at 250000 bit/s: ip "
           "link set " +
           plan.interface +
           " type can bitrate 250000), the base ID (--base), the wiring and the 120 ohm "
           "termination at both ends";
  }
  outcome.answered = true;
  outcome.report += "ATI board at base " + ids + ": " + Describe(info, status);
  if (plan.set_bitrate == 0 && plan.set_base < 0) return "";

  // The change, then the reset; the board keeps it from then on.
  if (plan.set_bitrate != 0) {
    const CanFrame f = hal::AtiRequest(plan.base, hal::kAtiOpSetBitrate, &rate_code, 1);
    if (bus.Send(f) != Status::kOk) return "the bus refused the bit-rate request";
  }
  if (plan.set_base >= 0) {
    const auto b = static_cast<std::uint8_t>(plan.set_base);
    const CanFrame f = hal::AtiRequest(plan.base, hal::kAtiOpSetBase, &b, 1);
    if (bus.Send(f) != Status::kOk) return "the bus refused the base-ID request";
  }
  if (bus.Send(hal::AtiRequest(plan.base, hal::kAtiOpReset, nullptr, 0)) != Status::kOk)
    return "the bus refused the reset";
  const std::uint64_t t0 = tick();
  while (tick() - t0 < kResetWaitNs) {
  }
  CanFrame stale;
  while (bus.Receive(stale) == Status::kOk) {
  }
  outcome.changed = true;
  const std::uint8_t new_base =
      plan.set_base >= 0 ? static_cast<std::uint8_t>(plan.set_base) : plan.base;
  if (plan.set_bitrate != 0) {
    outcome.report += "set: bit rate " + std::to_string(plan.set_bitrate) + " bit/s" +
                      (plan.set_base >= 0 ? ", base " + Hex(new_base) : "") +
                      "; the board was reset and runs at the new rate now. Bring " +
                      plan.interface + " to it and check:\n  ip link set " + plan.interface +
                      " down\n  ip link set " + plan.interface + " type can bitrate " +
                      std::to_string(plan.set_bitrate) + " restart-ms 100\n  ip link set " +
                      plan.interface + " up\n  tactus ati --can " + plan.interface + " --base " +
                      std::to_string(new_base) + "\n";
    return "";
  }
  if (!Identify(bus, new_base, plan.calibration, tick, info, status, why)) {
    return "the board was told base " + Hex(new_base) + " and reset, but does not answer on it (" +
           why + "): try its old base " + Hex(plan.base) + " again";
  }
  outcome.verified = true;
  outcome.report += "set: base " + Hex(new_base) + "; after the reset the board answers on it (" +
                    info.serial.data() + "). Set devices.ati_base = " + std::to_string(new_base) +
                    " in the configuration.\n";
  return "";
}

}  // namespace tactus::host
