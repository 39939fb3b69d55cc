// The Omni bridge datagrams (docs/hardware.md): a small process next to the haptic device
// (OpenHaptics, the open FireWire driver, a ROS node) sends the stylus state to tactus, and
// tactus sends the force to render back. Defined once here, used by both ends and by the
// reference sender (tests/support/omni_sender). Little-endian, fixed size, CRC-16/CCITT
// (the host link's) over every byte before it.
//
// Stylus (bridge -> tactus), 52 bytes:
//   0  u32 magic 0x314E4D4F ("OMN1")   4  u16 version (1)   6  u16 buttons (bit 0 grey,
//   bit 1 white)   8  u32 sequence   12  u64 timestamp_ns (bridge clock)
//   20 f32 x, y, z (m, device frame)   32  f32 qw, qx, qy, qz (unit)   48  u16 reserved
//   (50 u16 CRC)
// Force (tactus -> bridge), 32 bytes:
//   0  u32 magic 0x31464D4F ("OMF1")   4  u16 version (1)   6  u16 flags (bit 0 enabled)
//   8  u32 sequence   12  u32 stylus sequence it answers   16  f32 fx, fy, fz (N)
//   28 u16 reserved   (30 u16 CRC)
// The bridge must render zero once no force datagram has come for its timeout (tactus
// sends one every servo cycle, zero when its own stylus stream is stale): no force sticks.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/status.h"

namespace tactus::omni {

inline constexpr std::uint32_t kStylusMagic = 0x314E4D4F;  // "OMN1" little-endian
inline constexpr std::uint32_t kForceMagic = 0x31464D4F;   // "OMF1"
inline constexpr std::uint16_t kVersion = 1;
inline constexpr std::size_t kStylusBytes = 52;
inline constexpr std::size_t kForceBytes = 32;

struct StylusDatagram {
  bool grey = false, white = false;
  std::uint32_t sequence = 0;
  std::uint64_t timestamp_ns = 0;
  float position[3] = {0.0F, 0.0F, 0.0F};
  float orientation[4] = {1.0F, 0.0F, 0.0F, 0.0F};  // w, x, y, z
};

struct ForceDatagram {
  bool enabled = false;
  std::uint32_t sequence = 0;
  std::uint32_t stylus_sequence = 0;
  float force[3] = {0.0F, 0.0F, 0.0F};
};

void EncodeStylus(const StylusDatagram& d, std::uint8_t* out);  // kStylusBytes
void EncodeForce(const ForceDatagram& d, std::uint8_t* out);    // kForceBytes
// kOk; kCorrupt for a wrong length, magic, version, checksum or unknown button/flag bits;
// kNotFinite for a NaN or Inf; kInvalidArgument for a quaternion far from unit length.
Status DecodeStylus(const std::uint8_t* in, std::size_t length, StylusDatagram& d);
Status DecodeForce(const std::uint8_t* in, std::size_t length, ForceDatagram& d);

}  // namespace tactus::omni
