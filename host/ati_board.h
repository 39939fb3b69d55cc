// `tactus ati`: the ATI Net CAN OEM board's identity, and its bit rate and base ID set on
// the board itself (opcodes 0xE and 0xD, then the reset 0xC: ATI manual 9610-05-1030),
// over any CAN bus (SocketCAN, CAN frames in UDP, the simulated board in tests). A board as
// it ships runs at 250 kbit/s on base 0x20; tactus-fw polls it every millisecond, which
// needs 1 Mbit/s (docs/hardware.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "hal/can_bus.h"

namespace tactus::host {

struct AtiBoardPlan {
  std::uint8_t base = 0x20;        // the base ID the board answers on now
  std::uint8_t calibration = 0;    // the calibration to read (0..15)
  std::uint32_t set_bitrate = 0;   // bit/s to set (2M, 1M, 500k or 250k); 0: leave it
  int set_base = -1;               // the base ID to set (0..0x7F); -1: leave it
  std::string interface = "can0";  // named in the instructions for the new rate
};

// Waits about a millisecond and returns the time, ns (a fake clock in tests).
using AtiTick = std::function<std::uint64_t()>;

struct AtiBoardOutcome {
  bool refused = false;   // the plan itself cannot be (nothing was sent): bad usage
  bool answered = false;  // the board answered at the plan's base and the bus's rate
  bool changed = false;   // a new rate or base was sent and the board reset
  bool verified = false;  // a new base alone: the board answered on it after the reset
  std::string report;     // what it found and did, lines for the terminal
};

// Reads the identity (serial, firmware, units, counts per unit, the matrix's diagonal, the
// status word), then sets what the plan asks and resets the board. "" or the problem: a
// board that does not answer (the bus's rate, the base, the wiring named), a plan that
// cannot be (a rate the board has no code for, a base past 0x7F), a new base the board then
// does not answer on.
std::string RunAtiBoard(hal::CanBus& bus, const AtiBoardPlan& plan, const AtiTick& tick,
                        AtiBoardOutcome& outcome);

}  // namespace tactus::host
