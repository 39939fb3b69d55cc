// The Mitsubishi MELFA real-time external control packet (MXT; REFERENCE.md section 4):
// one 196-byte little-endian datagram both ways, UDP port 10000 on the robot controller.
// MxtWire fixes the layout with fixed-width fields, and static_asserts pin its size and
// every offset; the codec writes and reads bytes at those offsets explicitly, so it does not
// depend on the machine's byte order or padding.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/status.h"

namespace tactus::hal::mxt {

inline constexpr std::size_t kPacketBytes = 196;
inline constexpr std::uint16_t kControllerPort = 10000;

enum class Command : std::uint16_t { kNull = 0, kMove = 1, kEnd = 255 };

// Data types of dat..dat3 (SendType, RecvType, RecvType1..3).
enum class DataType : std::uint16_t {
  kNone = 0,
  kPose = 1,          // x, y, z mm; a, b, c rad; l1, l2; sflg1, sflg2
  kJoint = 2,         // j1..j8 rad
  kPulse = 3,         // j1..j8 encoder pulses
  kPoseFiltered = 4,  // the command after the controller's filter
  kJointFiltered = 5,
  kPulseFiltered = 6,
  kPoseEncoder = 7,  // encoder feedback
  kJointEncoder = 8,
  kPulseEncoder = 9,
  kCurrentCommand = 10,  // motor current command, %
  kCurrentFeedback = 11,
};
inline constexpr std::uint16_t kMaxDataType = 11;

// The wire layout, for the static_asserts and the offsets only (never memcpy'd).
struct MxtWire {
  std::uint16_t command;
  std::uint16_t send_type;
  std::uint16_t recv_type;
  std::uint16_t reserve;
  std::uint8_t dat[40];
  std::uint16_t send_io_type;
  std::uint16_t recv_io_type;
  std::uint16_t bit_top;
  std::uint16_t bit_mask;
  std::uint16_t io_data;
  std::uint16_t t_count;
  std::uint32_t c_count;
  std::uint16_t recv_type1;
  std::uint16_t reserve1;
  std::uint8_t dat1[40];
  std::uint16_t recv_type2;
  std::uint16_t reserve2;
  std::uint8_t dat2[40];
  std::uint16_t recv_type3;
  std::uint16_t reserve3;
  std::uint8_t dat3[40];
};
static_assert(sizeof(MxtWire) == kPacketBytes, "MXT packet is 196 bytes");
static_assert(offsetof(MxtWire, send_type) == 2 && offsetof(MxtWire, recv_type) == 4);
static_assert(offsetof(MxtWire, dat) == 8 && offsetof(MxtWire, send_io_type) == 48);
static_assert(offsetof(MxtWire, recv_io_type) == 50 && offsetof(MxtWire, bit_top) == 52);
static_assert(offsetof(MxtWire, bit_mask) == 54 && offsetof(MxtWire, io_data) == 56);
static_assert(offsetof(MxtWire, t_count) == 58 && offsetof(MxtWire, c_count) == 60);
static_assert(offsetof(MxtWire, recv_type1) == 64 && offsetof(MxtWire, dat1) == 68);
static_assert(offsetof(MxtWire, recv_type2) == 108 && offsetof(MxtWire, dat2) == 112);
static_assert(offsetof(MxtWire, recv_type3) == 152 && offsetof(MxtWire, dat3) == 156);

// One 40-byte data block: eight floats (POSE, JOINT) or int32 (PULSE), then POSE's flags.
struct Data {
  std::array<float, 8> f{};
  std::array<std::int32_t, 8> pulse{};  // used instead of f for the PULSE types
  std::uint32_t sflg1 = 0, sflg2 = 0;   // POSE only
};

struct Packet {
  Command command = Command::kNull;
  DataType send_type = DataType::kNone;
  DataType recv_type = DataType::kNone;
  Data dat;
  std::uint16_t send_io_type = 0, recv_io_type = 0, bit_top = 0, bit_mask = 0, io_data = 0;
  std::uint16_t t_count = 0;
  std::uint32_t c_count = 0;
  std::array<DataType, 3> recv_extra{};  // RecvType1..3
  std::array<Data, 3> dat_extra{};
};

// Writes exactly kPacketBytes.
void Encode(const Packet& p, std::uint8_t* out);
// kOk; kCorrupt for a wrong length, an unknown command or data type; kNotFinite for a
// NaN or Inf in a float block (the packet is still decoded, for the counters).
Status Decode(const std::uint8_t* in, std::size_t length, Packet& p);

}  // namespace tactus::hal::mxt
