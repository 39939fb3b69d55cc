// The host link: the framed, versioned protocol between the core (on the co-processor, in
// QEMU, or as tactus-fw) and the host, defined once here and used by both ends.
//
// Frame (big-endian fields, docs/host_link.md):
//   0       0xA5                     sync
//   1       version                  kHostLinkVersion (2; 1 before the host's mission)
//   2       type                     FrameType
//   3       sequence                 per sender, +1 per frame, wrapping at 256
//   4       length                   payload bytes, 0..kMaxPayload
//   5..     payload
//   5+len   CRC-16/CCITT-FALSE       (poly 0x1021, init 0xFFFF) over bytes 1..4+len
//
// The decoder takes bytes one at a time, resynchronises on the next 0xA5 after any bad
// frame, and says why each bad one was dropped. Heap-free; builds for the M7.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "common/status.h"

namespace tactus::link {

inline constexpr std::uint8_t kSync = 0xA5;
inline constexpr std::uint8_t kHostLinkVersion = 2;
inline constexpr std::size_t kMaxPayload = 200;
inline constexpr std::size_t kHeaderBytes = 5;
inline constexpr std::size_t kMaxFrameBytes = kHeaderBytes + kMaxPayload + 2;

enum class FrameType : std::uint8_t {
  kPilInputs = 0x01,   // host -> core: one controller step's inputs (processor in the loop)
  kPilOutputs = 0x02,  // core -> host: that step's outputs
  kPilSummary = 0x03,  // core -> host: the exploration's counters, when it has ended
                       // (also tactus-fw's answer to a summary request)
  kTelemetry = 0x10,   // tactus-fw -> host: a control step's outputs (common/fw_messages.h)
  kCommand = 0x11,     // host -> tactus-fw: command, heartbeat, limits (common/fw_messages.h)
  kSkill = 0x12,       // host -> tactus-fw: the host's mission's next skill (common/fw_messages.h)
  kPlane = 0x13,       // tactus-fw -> host: a plane that closed (common/fw_messages.h)
};

// One of the FrameType values (the decoder drops frames of any other type).
bool KnownType(std::uint8_t type);

std::uint16_t Crc16(const std::uint8_t* data, std::size_t length);

// Writes a frame into `out` (at least kHeaderBytes + length + 2 bytes); returns its size,
// or 0 when the payload is too long.
std::size_t EncodeFrame(FrameType type, std::uint8_t sequence, const std::uint8_t* payload,
                        std::size_t length, std::uint8_t* out);

struct Frame {
  FrameType type = FrameType::kPilInputs;
  std::uint8_t sequence = 0;
  std::uint8_t length = 0;
  std::array<std::uint8_t, kMaxPayload> payload{};
};

class FrameDecoder {
 public:
  // kBusy: more bytes needed; kOk: frame() holds a whole, checked frame; kCorrupt: a frame
  // was dropped (bad version, length or checksum; bytes before a sync are skipped silently
  // and counted in skipped()).
  Status Push(std::uint8_t byte);
  const Frame& frame() const { return frame_; }
  std::uint32_t dropped() const { return dropped_; }
  std::uint32_t skipped() const { return skipped_; }

 private:
  enum class Stage : std::uint8_t {
    kHunt,
    kVersion,
    kType,
    kSequence,
    kLength,
    kPayload,
    kCrcHigh,
    kCrcLow
  };
  Stage stage_ = Stage::kHunt;
  Frame frame_;
  std::size_t received_ = 0;
  std::uint16_t crc_ = 0;
  std::array<std::uint8_t, kHeaderBytes - 1 + kMaxPayload> checked_{};  // bytes 1..4+len
  std::uint32_t dropped_ = 0;
  std::uint32_t skipped_ = 0;
};

}  // namespace tactus::link
