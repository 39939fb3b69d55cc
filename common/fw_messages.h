// The host link's messages between tactus-fw (the core as a Linux process, or on the
// co-processor with real devices) and the host: telemetry out, commands in
// (common/host_link.h frames them; docs/host_link.md). Fields big-endian, floats IEEE-754
// single. The summary is kPilSummary's payload (common/pil_messages.h).
//
// kTelemetry payload (tactus-fw -> host), sent with every event and every 10 ms:
//   0  u64 now_ns           tactus-fw's clock (monotonic, from its start)
//   8  u8  health: 1 sensor running, 2 arm running (MXT handshake done), 4 real-time
//                  scheduling, 8 the last command was rejected
//   9  u8  rejected commands (count, wrapping)
//   10 ..  a kPilOutputs payload (the step's outputs; the pose attached every 10 ms)
// kCommand payload (host -> tactus-fw), sent at least every 20 ms: it is also the heartbeat
// the supervisor's link watchdog wants.                                          6 bytes
//   0  u8  command: 0 none (heartbeat), 1 start, 2 stop, 3 reset
//   1  u8  flags: 1 send the summary, 2 set the force limit, 4 quit
//   2  f32 force limit (N), read with flag 2
// Decoding checks the layout (length, unknown flags, command range, finite limits); the
// receiver checks the limits against the supervisor's compiled maxima, which the link can
// lower to but never raise beyond (firmware/core/safety/supervisor.h).
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/host_link.h"
#include "common/pil_messages.h"
#include "common/status.h"

namespace tactus::link {

inline constexpr std::uint8_t kHealthSensor = 1, kHealthArm = 2, kHealthRealtime = 4,
                              kHealthRejected = 8;

struct Telemetry {
  std::uint64_t now_ns = 0;
  std::uint8_t health = 0;
  std::uint8_t rejected = 0;
  PilOutputs outputs;
};

struct LinkCommand {
  std::uint8_t command = 0;  // tactus::Command's values
  bool want_summary = false, set_force_limit = false, quit = false;
  float force_limit_n = 0.0F;
};

inline constexpr std::size_t kLinkCommandBytes = 6;

std::size_t Encode(const Telemetry& m, std::uint8_t* out);
std::size_t Encode(const LinkCommand& m, std::uint8_t* out);
// kCorrupt for a wrong length or unknown flag; kInvalidArgument for a command past 3 or a
// force limit that is not finite.
Status Decode(const std::uint8_t* payload, std::size_t length, Telemetry& m);
Status Decode(const std::uint8_t* payload, std::size_t length, LinkCommand& m);

}  // namespace tactus::link
