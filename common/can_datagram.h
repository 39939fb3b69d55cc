// A classic CAN frame carried in one datagram (CAN over UDP), for a board or a simulated
// peer that is not on a local CAN bus: the simulated ATI board of the loopback rig, or a
// lab's CAN-to-Ethernet gateway. The 16 bytes are SocketCAN's struct can_frame as an x86
// Linux lays it out (docs/hardware.md), so a gateway can forward raw can_frames unchanged:
//
//   0  u32 LE  identifier and flags: bits 0..28 the ID, bit 31 extended (29-bit) ID,
//              bit 30 remote request, bit 29 error frame
//   4  u8      data length, 0..8
//   5  u8 x 3  reserved, sent as 0, ignored
//   8  u8 x 8  data (bytes past the length sent as 0)
//
// Heap-free, header-only; builds for the M7.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/byte_order.h"
#include "common/can_frame.h"
#include "common/status.h"

namespace tactus {

inline constexpr std::size_t kCanDatagramBytes = 16;
inline constexpr std::uint32_t kCanExtendedFlag = 0x80000000U;
inline constexpr std::uint32_t kCanRemoteFlag = 0x40000000U;
inline constexpr std::uint32_t kCanErrorFlag = 0x20000000U;

// `frame.id` carries its flags as above (an 11-bit ID has none). Writes 16 bytes; false for
// a length over 8.
inline bool EncodeCanDatagram(const CanFrame& frame, std::uint8_t* out) {
  if (frame.len > 8) return false;
  PutLe32(out, frame.id);
  out[4] = frame.len;
  out[5] = out[6] = out[7] = 0;
  for (std::size_t i = 0; i < 8; ++i) out[8 + i] = i < frame.len ? frame.data[i] : 0;
  return true;
}

// kCorrupt for a datagram that is not 16 bytes, a length over 8, or an 11-bit ID with bits
// above bit 10 set.
inline Status DecodeCanDatagram(const std::uint8_t* in, std::size_t length, CanFrame& frame) {
  if (length != kCanDatagramBytes || in[4] > 8) return Status::kCorrupt;
  const std::uint32_t id = GetLe32(in);
  const bool extended = (id & kCanExtendedFlag) != 0;
  if (!extended && (id & 0x1FFFFFFFU) > 0x7FFU) return Status::kCorrupt;
  frame.id = id;
  frame.len = in[4];
  for (std::size_t i = 0; i < 8; ++i) frame.data[i] = i < frame.len ? in[8 + i] : 0;
  return Status::kOk;
}

}  // namespace tactus
