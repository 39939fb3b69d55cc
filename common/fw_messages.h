// The host link's messages between tactus-fw (the core as a Linux process, or on the
// co-processor with real devices) and the host: telemetry out, commands in
// (common/host_link.h frames them; docs/host_link.md). Fields big-endian, floats IEEE-754
// single. The summary is kPilSummary's payload (common/pil_messages.h).
//
// kTelemetry payload (tactus-fw -> host), sent with every event and every 10 ms:
//   0  u64 now_ns           tactus-fw's clock (monotonic, from its start)
//   8  u8  health: 1 sensor running, 2 arm running (MXT handshake done), 4 real-time
//                  scheduling, 8 the last command was rejected, 16 the F/T board reset by
//                  its watchdog, 32 its configuration invalid (each seen on any sample
//                  since tactus-fw started)
//   9  u8  rejected commands (count, wrapping)
//   10 u8  the host's mission: 1 it runs, 2 a skill taken since its start
//   11 u16 the last skill taken (its sequence number)
//   13 u16 the last skill that ended
//   15 u8  how it ended (explore::SkillOutcome: 0 none, 1 arrived, 2 hit, 3 touched, 4 missed,
//          5 lost, 6 shaft_contact, 7 not_free, 8 trapped)
//   16 u8  skills refused since its start (count, wrapping)
//   17 ..  a kPilOutputs payload (the step's outputs; the pose attached every 10 ms)
// kCommand payload (host -> tactus-fw), sent at least every 20 ms: it is also the heartbeat
// the supervisor's link watchdog wants.                                          6 bytes
//   0  u8  command: 0 none (heartbeat), 1 start, 2 stop, 3 reset, 5 start the host's mission
//   1  u8  flags: 1 send the summary, 2 set the force limit, 4 quit
//   2  f32 force limit (N), read with flag 2
// kSkill payload (host -> tactus-fw): the host's mission's next skill
// (firmware/core/explore/host_mission.h), sent again with every command until the telemetry
// says it ended (a resend changes nothing).                                          31 bytes
//   0  u16 sequence: the next after the last one taken
//   2  u8  kind: 1 move, 2 touch
//   3  f32 x 3  move: the tip centre's target (m, world); touch: its direction (world)
//   15 f32 x 3  move: the tool's tilt there (a rotation vector, rad, world); touch: zero
//   27 f32 touch: its travel (m); move: zero
// kPlane payload (tactus-fw -> host): a plane that closed, once, in the order they close (a
// new frame type: a host that does not know it drops it; the version stays 2).   23 bytes
//   0  u8  index: the plane's place among the closed ones (0 the first)
//   1  f32 z (m, world: the tip centre's height)
//   5  f32 x 2  the contour's centroid (m, world)
//   13 f32 radius: the contact points' mean distance from the centroid (m)
//   17 f32 the tip centre's largest distance from it (m)
//   21 u16 contacts on the plane
// Decoding checks the layout (length, unknown flags, command range, finite limits); the
// receiver checks the limits against the supervisor's compiled maxima, which the link can
// lower to but never raise beyond (firmware/core/safety/supervisor.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/host_link.h"
#include "common/pil_messages.h"
#include "common/status.h"

namespace tactus::link {

inline constexpr std::uint8_t kHealthSensor = 1, kHealthArm = 2, kHealthRealtime = 4,
                              kHealthRejected = 8;
// Seen on any F/T sample since tactus-fw started (the sensor's non-critical status: ATI bits
// 0 and 8): the board reset by its watchdog (its manual: replace it), its configuration
// invalid.
inline constexpr std::uint8_t kHealthFtWatchdogReset = 16, kHealthFtInvalidConfig = 32;

struct Telemetry {
  std::uint64_t now_ns = 0;
  std::uint8_t health = 0;
  std::uint8_t rejected = 0;
  std::uint8_t skill_flags = 0;  // kSkillRuns, kSkillTaken
  std::uint16_t skill_taken = 0, skill_ended = 0;
  std::uint8_t skill_outcome = 0;
  std::uint8_t skills_refused = 0;
  PilOutputs outputs;
};

struct SkillMessage {
  std::uint16_t sequence = 0;
  std::uint8_t kind = 1;          // explore::SkillKind's values
  std::array<float, 3> vector{};  // the target or the direction
  std::array<float, 3> tilt{};
  float travel = 0.0F;
};

inline constexpr std::size_t kSkillMessageBytes = 31;
// The last explore::SkillOutcome value (telemetry's skill_outcome).
inline constexpr std::uint8_t kLastSkillOutcome = 8;

inline constexpr std::uint8_t kSkillRuns = 1, kSkillTaken = 2;

struct LinkCommand {
  std::uint8_t command = 0;  // tactus::Command's values
  bool want_summary = false, set_force_limit = false, quit = false;
  float force_limit_n = 0.0F;
};

inline constexpr std::size_t kLinkCommandBytes = 6;

struct PlaneMessage {
  std::uint8_t index = 0;
  float z = 0.0F;
  std::array<float, 2> centroid{};
  float radius = 0.0F, tip_radius_max = 0.0F;
  std::uint16_t contacts = 0;
};

inline constexpr std::size_t kPlaneMessageBytes = 23;

std::size_t Encode(const Telemetry& m, std::uint8_t* out);
std::size_t Encode(const LinkCommand& m, std::uint8_t* out);
std::size_t Encode(const SkillMessage& m, std::uint8_t* out);
std::size_t Encode(const PlaneMessage& m, std::uint8_t* out);
// kCorrupt for a wrong length or unknown flag; kInvalidArgument for a command past 3 or a
// force limit that is not finite.
Status Decode(const std::uint8_t* payload, std::size_t length, Telemetry& m);
Status Decode(const std::uint8_t* payload, std::size_t length, LinkCommand& m);
// kCorrupt for a wrong length; kInvalidArgument for an unknown kind or a field not finite.
Status Decode(const std::uint8_t* payload, std::size_t length, SkillMessage& m);
// kCorrupt for a wrong length; kInvalidArgument for a field not finite or a negative radius.
Status Decode(const std::uint8_t* payload, std::size_t length, PlaneMessage& m);

}  // namespace tactus::link
