// The processor-in-the-loop messages of the host link (common/host_link.h): one controller
// step's inputs from the host's simulated devices, its outputs back, and the run's
// counters at the end. Plain structs (the core's types are converted at each end), fields
// big-endian, floats as IEEE-754 single (the UART is the bottleneck: docs/host_link.md).
//
// kPilInputs payload:
//   0  u64 now_ns
//   8  u8  flags: 1 ft_new, 2 joints_new, 4 arm_cycle, 8 link_alive, 16 want_pose,
//                 32 want_summary
//   9  u8  command (0 none, 1 start, 2 stop, 3 reset)
//   10 u8  arm_status (the core's Status of the arm's answer)
//   11 u16 ft_device_status
//   13 f32 x 6 ft_raw (Fx, Fy, Fz N, Tx, Ty, Tz N*m, sensor frame)
//   37 f32 x 6 joints (rad), only with joints_new                      37 or 61 bytes
// kPilOutputs payload:
//   0  u8  flags: 1 arm_command_valid, 2 transitioned, 4 contact_recorded, 8 in_contact,
//                 16 done, 32 pose attached
//   1  u8  state, 2 u8 reason, 3 u8 trip (explore::State, Reason, safety::Trip values)
//   4  f32 x 6 arm_command (rad), only with arm_command_valid
//   .. contact, only with contact_recorded: f32 x 3 point (m, world), f32 x 3 outward
//      normal, f32 normal_force, f32 deformation, f32 stiffness, u16 plane, u8 status
//   .. pose, only when attached (asked for, or with a transition or a contact): f32 x 3
//      tip centre (m, world), f32 x 3 sensor origin, f32 x 6 conditioned wrench
// kPilSummary payload: u8 planes_closed, u8 planes_given_up, u8 top_contacts,
//   u16 supervisor trips, u8 trip, f32 stiffness, u8 done                    10 bytes
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/status.h"

namespace tactus::link {

struct PilInputs {
  std::uint64_t now_ns = 0;
  bool ft_new = false, joints_new = false, arm_cycle = false, link_alive = false;
  bool want_pose = false, want_summary = false;
  std::uint8_t command = 0;
  std::uint8_t arm_status = 0;
  std::uint16_t ft_device_status = 0;
  std::array<float, 6> ft_raw{};
  std::array<float, 6> joints{};
};

struct PilContact {
  std::array<float, 3> point{}, normal{};
  float normal_force = 0.0F, deformation = 0.0F, stiffness = 0.0F;
  std::uint16_t plane = 0;
  std::uint8_t status = 0;
};

struct PilOutputs {
  bool arm_command_valid = false, transitioned = false, contact_recorded = false;
  bool in_contact = false, done = false, pose = false;
  std::uint8_t state = 0, reason = 0, trip = 0;
  std::array<float, 6> arm_command{};
  PilContact contact;
  std::array<float, 3> tip{}, sensor_origin{};
  std::array<float, 6> wrench{};
};

struct PilSummary {
  std::uint8_t planes_closed = 0, planes_given_up = 0, top_contacts = 0;
  std::uint16_t supervisor_trips = 0;
  std::uint8_t trip = 0;
  float stiffness = 0.0F;
  bool done = false;
};

// Encoders write the payload into `out` (kMaxPayload bytes) and return its length.
// Decoders return kCorrupt when the length does not match what the flags announce.
std::size_t Encode(const PilInputs& m, std::uint8_t* out);
std::size_t Encode(const PilOutputs& m, std::uint8_t* out);
std::size_t Encode(const PilSummary& m, std::uint8_t* out);
Status Decode(const std::uint8_t* payload, std::size_t length, PilInputs& m);
Status Decode(const std::uint8_t* payload, std::size_t length, PilOutputs& m);
Status Decode(const std::uint8_t* payload, std::size_t length, PilSummary& m);

}  // namespace tactus::link
